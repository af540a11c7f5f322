#pragma once
/// @file params.hpp
/// Parameter descriptors: each field of a `*Params` struct is declared once, in the struct's
/// `visit()`, with its name, default, valid range and one-line description. Everything else
/// (defaults, validation, JSON config, CLI flags, Python keywords, help text, repr) is derived
/// from that one list.
///
/// A parameter struct looks like this:
/// @code
///   struct CdParams {
///     int batch_size;
///     double learning_rate;
///     FETRANS_PARAMS(CdParams)  // defines the constructor that applies the defaults
///     template <class Visitor> void visit(Visitor&& v) {
///       v(fetrans::param("batch_size", batch_size, 100).min(1).help("frames per minibatch"));
///       v(fetrans::param("learning_rate", learning_rate, 1e-3).above(0.0).help("step size"));
///     }
///   };
/// @endcode
/// Supported field types: bool, int, std::int64_t, double, std::string and enums (enums and
/// strings may list their choices; an enum must).

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "fetrans/core/errors.hpp"

namespace fetrans {

/// The kinds of value a parameter can hold, as front-ends see them.
enum class ParamKind { Bool, Integer, Real, Text };

/// One declared parameter: a reference to the field and everything said about it.
template <class T>
class Param {
  static_assert(std::is_same_v<T, bool> || std::is_same_v<T, int> ||
                    std::is_same_v<T, std::int64_t> || std::is_same_v<T, double> ||
                    std::is_same_v<T, std::string> || std::is_enum_v<T>,
                "fetrans::Param: unsupported parameter type");

 public:
  Param(const char* name, T& field, T default_value)
      : name_(name), field_(&field), default_(std::move(default_value)) {}

  /// Inclusive lower bound.
  Param&& min(T lo) && { lo_ = lo; return std::move(*this); }
  /// Inclusive upper bound.
  Param&& max(T hi) && { hi_ = hi; return std::move(*this); }
  /// Exclusive lower bound (e.g. a learning rate must be > 0).
  Param&& above(T lo) && { lo_ = lo; lo_open_ = true; return std::move(*this); }
  Param&& help(const char* text) && { help_ = text; return std::move(*this); }
  /// The allowed values with their spellings (required for enums; optional for strings).
  Param&& choices(std::vector<std::pair<std::string, T>> named) && {
    choices_ = std::move(named);
    return std::move(*this);
  }

  const std::string& name() const { return name_; }
  const std::string& description() const { return help_; }
  T& field() const { return *field_; }
  const T& default_value() const { return default_; }
  const std::optional<T>& lower() const { return lo_; }
  bool lower_open() const { return lo_open_; }
  const std::optional<T>& upper() const { return hi_; }
  const std::vector<std::pair<std::string, T>>& named_choices() const { return choices_; }

 private:
  std::string name_;
  T* field_;
  T default_;
  std::optional<T> lo_, hi_;
  bool lo_open_ = false;
  std::string help_;
  std::vector<std::pair<std::string, T>> choices_;
};

/// Declare a parameter; used inside `visit()`.
template <class T, class D>
Param<T> param(const char* name, T& field, D&& default_value) {
  return Param<T>(name, field, T(std::forward<D>(default_value)));
}

/// A parameter seen through a type-erased handle, bound to one struct instance. This is what the
/// CLI, the JSON config and the Python bindings iterate over.
struct ParamEntry {
  std::string name;
  std::string description;
  ParamKind kind;
  std::string default_text;          ///< the default, formatted as it would be typed
  std::string range_text;            ///< e.g. "[1, 1000]", "> 0", "one of: per_dim, global"
  std::vector<std::string> choices;  ///< allowed spellings, empty when free
  std::function<std::string()> get_text;
  std::function<void(const std::string&)> set_text;  ///< parses and validates; throws InvalidArgument
  std::function<nlohmann::json()> get_json;
  std::function<void(const nlohmann::json&)> set_json;  ///< type-checks and validates
};

namespace detail {

template <class T>
constexpr ParamKind kind_of() {
  if constexpr (std::is_same_v<T, bool>) return ParamKind::Bool;
  else if constexpr (std::is_integral_v<T>) return ParamKind::Integer;
  else if constexpr (std::is_floating_point_v<T>) return ParamKind::Real;
  else return ParamKind::Text;
}

std::string format_real(double value);
bool parse_bool(const std::string& text, bool& out);
bool parse_int64(const std::string& text, std::int64_t& out);
bool parse_real(const std::string& text, double& out);
std::string join(const std::vector<std::string>& items, const char* separator);

template <class T>
std::string format_value(const Param<T>& p, const T& value) {
  if constexpr (std::is_same_v<T, bool>) {
    return value ? "true" : "false";
  } else if constexpr (std::is_enum_v<T>) {
    for (const auto& [spelling, v] : p.named_choices())
      if (v == value) return spelling;
    return "<invalid " + p.name() + ">";
  } else if constexpr (std::is_same_v<T, std::string>) {
    return value;
  } else if constexpr (std::is_integral_v<T>) {
    return std::to_string(value);
  } else {
    return format_real(value);
  }
}

template <class T>
std::vector<std::string> choice_names(const Param<T>& p) {
  std::vector<std::string> names;
  for (const auto& choice : p.named_choices()) names.push_back(choice.first);
  return names;
}

template <class T>
std::string range_text(const Param<T>& p) {
  if (!p.named_choices().empty()) return "one of: " + join(choice_names(p), ", ");
  if constexpr (std::is_arithmetic_v<T> && !std::is_same_v<T, bool>) {
    const auto& lo = p.lower();
    const auto& hi = p.upper();
    if (lo && hi) return (p.lower_open() ? "(" : "[") + format_value(p, *lo) + ", " +
                         format_value(p, *hi) + "]";
    if (lo) return (p.lower_open() ? "> " : ">= ") + format_value(p, *lo);
    if (hi) return "<= " + format_value(p, *hi);
  }
  return "";
}

/// Throws InvalidArgument if `value` is not allowed for `p`. `owner` names the struct.
template <class T>
void check_value(const Param<T>& p, const T& value, const std::string& owner) {
  auto fail = [&](const std::string& why) {
    throw InvalidArgument(owner + ": " + p.name() + " (" + format_value(p, value) + ") " + why);
  };
  if constexpr (std::is_floating_point_v<T>) {
    if (!std::isfinite(value)) fail("must be a finite number");
  }
  if (!p.named_choices().empty()) {
    for (const auto& choice : p.named_choices())
      if (choice.second == value) return;
    fail("must be " + range_text(p));
  }
  if constexpr (std::is_arithmetic_v<T> && !std::is_same_v<T, bool>) {
    if (const auto& lo = p.lower()) {
      if (p.lower_open() ? !(value > *lo) : value < *lo)
        fail((p.lower_open() ? "must be greater than " : "is below its minimum ") +
             format_value(p, *lo));
    }
    if (const auto& hi = p.upper()) {
      if (value > *hi) fail("is above its maximum " + format_value(p, *hi));
    }
  }
}

/// Parses `text` as a value of `p`'s type; throws InvalidArgument naming the parameter.
template <class T>
T parse_value(const Param<T>& p, const std::string& text, const std::string& owner) {
  auto fail = [&](const char* expected) -> T {
    throw InvalidArgument(owner + ": " + p.name() + ": cannot read '" + text + "' as " +
                          expected);
  };
  if constexpr (std::is_same_v<T, bool>) {
    bool value;
    return parse_bool(text, value) ? value : fail("a boolean (true/false)");
  } else if constexpr (std::is_enum_v<T>) {
    for (const auto& [spelling, value] : p.named_choices())
      if (spelling == text) return value;
    throw InvalidArgument(owner + ": " + p.name() + " (" + text + ") must be " + range_text(p));
  } else if constexpr (std::is_same_v<T, std::string>) {
    return text;
  } else if constexpr (std::is_integral_v<T>) {
    std::int64_t value;
    if (!parse_int64(text, value) || value < std::numeric_limits<T>::min() ||
        value > std::numeric_limits<T>::max())
      return fail("an integer");
    return static_cast<T>(value);
  } else {
    double value;
    return parse_real(text, value) ? value : fail("a number");
  }
}

template <class T>
nlohmann::json to_json_value(const Param<T>& p, const T& value) {
  if constexpr (std::is_enum_v<T>) return format_value(p, value);
  else return value;
}

template <class T>
T from_json_value(const Param<T>& p, const nlohmann::json& j, const std::string& owner) {
  auto fail = [&](const char* expected) -> T {
    throw InvalidArgument(owner + ": " + p.name() + ": expected " + expected + ", got " +
                          j.dump());
  };
  if constexpr (std::is_same_v<T, bool>) {
    return j.is_boolean() ? j.get<bool>() : fail("a boolean");
  } else if constexpr (std::is_enum_v<T>) {
    return j.is_string() ? parse_value(p, j.get<std::string>(), owner) : fail("a string");
  } else if constexpr (std::is_same_v<T, std::string>) {
    return j.is_string() ? j.get<std::string>() : fail("a string");
  } else if constexpr (std::is_integral_v<T>) {
    if (!j.is_number_integer()) return fail("an integer");
    return parse_value(p, j.dump(), owner);  // range of T checked by the text parser
  } else {
    return j.is_number() ? j.get<double>() : fail("a number");
  }
}

template <class Params>
std::string owner_name() {
  return Params::params_name;
}

}  // namespace detail

/// Resets every parameter of `params` to its declared default.
template <class Params>
void reset_defaults(Params& params) {
  params.visit([](auto&& p) { p.field() = p.default_value(); });
}

/// Throws InvalidArgument for the first parameter outside its declared range, naming the
/// struct, the parameter and the value.
template <class Params>
void validate(const Params& params) {
  Params copy = params;
  copy.visit([](auto&& p) { detail::check_value(p, p.field(), detail::owner_name<Params>()); });
}

/// Type-erased handles to each parameter of `params`, in declaration order. The handles point
/// into `params`, which must outlive them.
template <class Params>
std::vector<ParamEntry> param_entries(Params& params) {
  std::vector<ParamEntry> entries;
  const std::string owner = detail::owner_name<Params>();
  params.visit([&](auto&& declared) {
    using P = std::decay_t<decltype(declared)>;
    auto p = std::make_shared<P>(std::move(declared));
    ParamEntry e;
    e.name = p->name();
    e.description = p->description();
    e.kind = detail::kind_of<std::decay_t<decltype(p->field())>>();
    e.default_text = detail::format_value(*p, p->default_value());
    e.range_text = detail::range_text(*p);
    e.choices = detail::choice_names(*p);
    e.get_text = [p] { return detail::format_value(*p, p->field()); };
    e.set_text = [p, owner](const std::string& text) {
      auto value = detail::parse_value(*p, text, owner);
      detail::check_value(*p, value, owner);
      p->field() = std::move(value);
    };
    e.get_json = [p] { return detail::to_json_value(*p, p->field()); };
    e.set_json = [p, owner](const nlohmann::json& j) {
      auto value = detail::from_json_value(*p, j, owner);
      detail::check_value(*p, value, owner);
      p->field() = std::move(value);
    };
    entries.push_back(std::move(e));
  });
  return entries;
}

/// Sets one parameter from text (as typed on a command line). Throws InvalidArgument for an
/// unknown name, an unreadable value or a value out of range.
template <class Params>
void set_param(Params& params, const std::string& name, const std::string& text) {
  for (auto& entry : param_entries(params)) {
    if (entry.name == name) return entry.set_text(text);
  }
  std::vector<std::string> names;
  for (const auto& entry : param_entries(params)) names.push_back(entry.name);
  throw InvalidArgument(detail::owner_name<Params>() + ": unknown parameter '" + name +
                        "' (known: " + detail::join(names, ", ") + ")");
}

/// All parameters as a JSON object, in declaration order.
template <class Params>
nlohmann::ordered_json params_to_json(const Params& params) {
  Params copy = params;
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  for (const auto& entry : param_entries(copy)) j[entry.name] = entry.get_json();
  return j;
}

/// Sets the parameters present in `j` (others keep their value). Unknown keys, wrong types and
/// values out of range throw InvalidArgument naming the key.
template <class Params>
void params_from_json(Params& params, const nlohmann::json& j) {
  const std::string owner = detail::owner_name<Params>();
  if (!j.is_object()) throw InvalidArgument(owner + ": expected a JSON object, got " + j.dump());
  auto entries = param_entries(params);
  for (auto it = j.begin(); it != j.end(); ++it) {
    bool known = false;
    for (auto& entry : entries) {
      if (entry.name == it.key()) {
        entry.set_json(*it);
        known = true;
        break;
      }
    }
    if (!known) {
      std::vector<std::string> names;
      for (const auto& entry : entries) names.push_back(entry.name);
      throw InvalidArgument(owner + ": unknown parameter '" + it.key() + "' (known: " +
                            detail::join(names, ", ") + ")");
    }
  }
}

template <class Params>
void params_from_json(Params& params, const nlohmann::ordered_json& j) {
  params_from_json(params, nlohmann::json::parse(j.dump()));
}

/// "CdParams(batch_size=100, learning_rate=0.001)": for logs and Python's repr.
template <class Params>
std::string params_repr(const Params& params) {
  Params copy = params;
  std::vector<std::string> parts;
  for (const auto& entry : param_entries(copy)) {
    const bool quoted = entry.kind == ParamKind::Text;
    parts.push_back(entry.name + "=" + (quoted ? "'" + entry.get_text() + "'" : entry.get_text()));
  }
  return detail::owner_name<Params>() + "(" + detail::join(parts, ", ") + ")";
}

}  // namespace fetrans

/// Inside a parameter struct: names it for error messages and defines the default constructor,
/// which applies the defaults declared in visit().
#define FETRANS_PARAMS(Type)                              \
  static constexpr const char* params_name = #Type;       \
  Type() { ::fetrans::reset_defaults(*this); }
