#include "fetrans/io/textgrid.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>

#include "fetrans/core/errors.hpp"
#include "fetrans/io/atomic_file.hpp"
#include "text_util.hpp"

namespace fetrans {

namespace {

// Times closer than this are equal: aligners print times rounded, so neighbouring intervals
// may overlap by a rounding error.
constexpr double kTimeTolerance = 1e-7;

struct Token {
  enum Kind { Number, String, Flag, End } kind = End;
  std::string text;  // the string's content, the flag's name, or the number as written
  double number = 0.0;
  std::int64_t line = 0;
};

// Praat's text formats as a stream of numbers, strings and flags: everything else is decoration.
class Tokens {
 public:
  Tokens(const std::string& text, const std::string& source) : s_(text), source_(source) {}

  Token next() {
    skip_decoration();
    Token t;
    t.line = line_;
    if (i_ >= s_.size()) return t;
    const char c = s_[i_];
    if (c == '"') {
      t.kind = Token::String;
      ++i_;
      for (;;) {
        if (i_ >= s_.size())
          throw ParseError(source_, ParseError::Line{t.line}, "string not closed by a '\"'");
        if (s_[i_] == '"') {
          if (i_ + 1 < s_.size() && s_[i_ + 1] == '"') {  // "" is an escaped quote
            t.text.push_back('"');
            i_ += 2;
            continue;
          }
          ++i_;
          break;
        }
        if (s_[i_] == '\n') ++line_;
        t.text.push_back(s_[i_++]);
      }
    } else if (c == '<') {
      t.kind = Token::Flag;
      const std::size_t close = s_.find('>', i_);
      if (close == std::string::npos)
        throw ParseError(source_, ParseError::Line{line_}, "flag not closed by a '>'");
      t.text = s_.substr(i_ + 1, close - i_ - 1);
      i_ = close + 1;
    } else {
      t.kind = Token::Number;
      const std::size_t start = i_;
      while (i_ < s_.size() && !std::isspace(static_cast<unsigned char>(s_[i_])) && s_[i_] != '!')
        ++i_;
      t.text = s_.substr(start, i_ - start);
      if (!text_detail::parse_double(t.text, t.number))
        throw ParseError(source_, ParseError::Line{t.line},
                         text_detail::is_non_finite_spelling(t.text)
                             ? "non-finite number '" + t.text + "'"
                             : "expected a number, found '" + t.text + "'");
    }
    return t;
  }

  const std::string& source() const { return source_; }

 private:
  static bool starts_number(char c) {
    return std::isdigit(static_cast<unsigned char>(c)) || c == '-' || c == '+' || c == '.';
  }

  // Skips spaces, `!` comments, `[...]` indices and words such as `xmin`, `=` or `item:` --
  // but not words spelling NaN or infinity where a number would be, which must be reported.
  void skip_decoration() {
    while (i_ < s_.size()) {
      const char c = s_[i_];
      if (c == '\n') {
        ++line_;
        ++i_;
      } else if (std::isspace(static_cast<unsigned char>(c))) {
        ++i_;
      } else if (c == '!') {
        while (i_ < s_.size() && s_[i_] != '\n') ++i_;
      } else if (c == '[') {
        while (i_ < s_.size() && s_[i_] != ']' && s_[i_] != '\n') ++i_;
        if (i_ < s_.size() && s_[i_] == ']') ++i_;
      } else if (c == '"' || c == '<' || starts_number(c)) {
        return;
      } else {
        const std::size_t start = i_;
        while (i_ < s_.size() && !std::isspace(static_cast<unsigned char>(s_[i_])) &&
               s_[i_] != '"' && s_[i_] != '<' && s_[i_] != '!' && s_[i_] != '[')
          ++i_;
        if (text_detail::is_non_finite_spelling(s_.substr(start, i_ - start)))
          throw ParseError(source_, ParseError::Line{line_},
                           "non-finite number '" + s_.substr(start, i_ - start) + "'");
      }
    }
  }

  const std::string& s_;
  std::string source_;
  std::size_t i_ = 0;
  std::int64_t line_ = 1;
};

const char* kind_name(Token::Kind k) {
  switch (k) {
    case Token::Number: return "a number";
    case Token::String: return "a string";
    case Token::Flag: return "a <flag>";
    default: return "the end of the file";
  }
}

Token expect(Tokens& tokens, Token::Kind kind, const char* what) {
  Token t = tokens.next();
  if (t.kind != kind)
    throw ParseError(tokens.source(), ParseError::Line{t.line},
                     std::string("expected ") + what + " (" + kind_name(kind) + "), found " +
                         (t.kind == Token::End ? std::string(kind_name(t.kind))
                                               : std::string(kind_name(t.kind)) + " '" + t.text + "'"));
  return t;
}

std::int64_t expect_count(Tokens& tokens, const char* what, std::int64_t limit) {
  const Token t = expect(tokens, Token::Number, what);
  if (t.number < 0 || t.number != std::floor(t.number) || t.number > static_cast<double>(limit))
    throw ParseError(tokens.source(), ParseError::Line{t.line},
                     std::string("expected ") + what + " (a count from 0 to " +
                         std::to_string(limit) + "), found " + t.text);
  return static_cast<std::int64_t>(t.number);
}

}  // namespace

namespace {

std::vector<LabelTier> parse_textgrid_text(const std::string& bytes, const std::string& source) {
  const std::string text = text_detail::to_utf8(bytes, source);
  if (text.rfind("ooBinaryFile", 0) == 0)
    throw ParseError(source, ParseError::Line{1},
                     "binary TextGrid; save it from Praat as a text file (long or short)");
  Tokens tokens(text, source);
  const Token file_type = expect(tokens, Token::String, "File type = \"ooTextFile\"");
  if (file_type.text != "ooTextFile" && file_type.text != "ooTextFile short")
    throw ParseError(source, ParseError::Line{file_type.line},
                     "file type '" + file_type.text + "', expected \"ooTextFile\": not a TextGrid");
  const Token object_class = expect(tokens, Token::String, "Object class = \"TextGrid\"");
  if (object_class.text != "TextGrid")
    throw ParseError(source, ParseError::Line{object_class.line},
                     "object class '" + object_class.text + "', expected \"TextGrid\"");
  const double grid_min = expect(tokens, Token::Number, "the grid's xmin").number;
  const Token grid_max = expect(tokens, Token::Number, "the grid's xmax");
  if (grid_max.number < grid_min)
    throw ParseError(source, ParseError::Line{grid_max.line},
                     "grid xmax " + grid_max.text + " is before its xmin");

  std::vector<LabelTier> tiers;
  Token t = tokens.next();
  if (t.kind == Token::End) return tiers;
  if (t.kind == Token::Flag) {
    if (t.text == "absent") return tiers;
    if (t.text != "exists")
      throw ParseError(source, ParseError::Line{t.line},
                       "expected <exists> or <absent>, found <" + t.text + ">");
    t = tokens.next();
  }
  if (t.kind != Token::Number || t.number < 0 || t.number != std::floor(t.number) ||
      t.number > static_cast<double>(text.size()))
    throw ParseError(source, ParseError::Line{t.line},
                     "expected the number of tiers, found " + (t.kind == Token::End ? std::string("the end of the file") : "'" + t.text + "'"));
  const auto n_tiers = static_cast<std::int64_t>(t.number);
  const auto limit = static_cast<std::int64_t>(text.size());  // each item takes a few bytes
  for (std::int64_t k = 0; k < n_tiers; ++k) {
    const Token tier_class = expect(tokens, Token::String, "a tier class");
    LabelTier tier;
    if (tier_class.text == "TextTier") {
      tier.is_point_tier = true;
    } else if (tier_class.text != "IntervalTier") {
      throw ParseError(source, ParseError::Line{tier_class.line},
                       "tier class '" + tier_class.text + "', expected \"IntervalTier\" or \"TextTier\"");
    }
    tier.name = expect(tokens, Token::String, "a tier name").text;
    const std::string where = "tier '" + tier.name + "'";
    const double tier_min = expect(tokens, Token::Number, "the tier's xmin").number;
    const Token tier_max = expect(tokens, Token::Number, "the tier's xmax");
    if (tier_max.number < tier_min)
      throw ParseError(source, ParseError::Line{tier_max.line}, where + ": xmax before xmin");
    const std::int64_t n = expect_count(tokens, "the number of intervals or points", limit);
    // n is only bounded by the file size: reserve a little, let a real long tier grow.
    tier.intervals.reserve(static_cast<std::size_t>(std::min<std::int64_t>(n, 1024)));
    double previous_end = -INFINITY;
    for (std::int64_t i = 0; i < n; ++i) {
      LabelInterval interval;
      const Token start = expect(tokens, Token::Number, tier.is_point_tier ? "a point's time" : "an interval's xmin");
      interval.start = start.number;
      if (tier.is_point_tier) {
        interval.end = interval.start;
      } else {
        const Token end = expect(tokens, Token::Number, "an interval's xmax");
        interval.end = end.number;
        if (interval.end < interval.start)
          throw ParseError(source, ParseError::Line{end.line},
                           where + ": interval " + std::to_string(i + 1) + " goes backwards (" +
                               start.text + " to " + end.text + ")");
      }
      if (interval.start < previous_end - kTimeTolerance)
        throw ParseError(source, ParseError::Line{start.line},
                         where + ": " + (tier.is_point_tier ? "point " : "interval ") +
                             std::to_string(i + 1) + " starts at " + start.text +
                             (tier.is_point_tier ? ", before the previous point"
                                                 : ", before the previous interval ends (" +
                                                       text_detail::format_double(previous_end) + ")"));
      previous_end = interval.end;
      interval.label = expect(tokens, Token::String, tier.is_point_tier ? "a point's mark" : "an interval's text").text;
      tier.intervals.push_back(std::move(interval));
    }
    tiers.push_back(std::move(tier));
  }
  return tiers;
}

}  // namespace

std::vector<LabelTier> parse_textgrid(const std::string& bytes, const std::string& source) {
  return text_detail::with_printable_errors([&] { return parse_textgrid_text(bytes, source); });
}

std::vector<LabelTier> read_textgrid(const std::string& path) {
  return parse_textgrid(read_file(path), path);
}

namespace {

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

void check_tiers(const std::vector<LabelTier>& tiers, double xmin, double xmax) {
  if (!std::isfinite(xmin) || !std::isfinite(xmax) || xmax < xmin)
    throw InvalidArgument("write_textgrid: the grid [" + text_detail::format_double(xmin) + ", " +
                          text_detail::format_double(xmax) + "] must be finite with xmin <= xmax");
  for (const auto& tier : tiers) {
    double previous_end = xmin;
    for (std::size_t i = 0; i < tier.intervals.size(); ++i) {
      const auto& v = tier.intervals[i];
      const std::string where = "write_textgrid: tier '" + tier.name + "' interval " +
                                std::to_string(i + 1) + " [" + text_detail::format_double(v.start) +
                                ", " + text_detail::format_double(v.end) + "]";
      if (!std::isfinite(v.start) || !std::isfinite(v.end) || v.end < v.start)
        throw InvalidArgument(where + " is not finite or goes backwards");
      if (v.start < previous_end - kTimeTolerance || v.end > xmax + kTimeTolerance)
        throw InvalidArgument(where + (v.end > xmax + kTimeTolerance
                                           ? " ends after the grid's xmax"
                                           : " overlaps the previous one or starts before xmin"));
      if (tier.is_point_tier && v.end != v.start)
        throw InvalidArgument(where + " is an interval in a point tier");
      previous_end = v.end;
    }
  }
}

}  // namespace

std::string format_textgrid(const std::vector<LabelTier>& tiers, double xmin, double xmax) {
  check_tiers(tiers, xmin, xmax);
  using text_detail::format_double;
  std::string out;
  out += "File type = \"ooTextFile\"\nObject class = \"TextGrid\"\n\n";
  out += "xmin = " + format_double(xmin) + " \nxmax = " + format_double(xmax) + " \n";
  out += "tiers? <exists> \nsize = " + std::to_string(tiers.size()) + " \nitem []: \n";
  for (std::size_t k = 0; k < tiers.size(); ++k) {
    const auto& tier = tiers[k];
    out += "    item [" + std::to_string(k + 1) + "]:\n";
    out += std::string("        class = ") + (tier.is_point_tier ? "\"TextTier\"" : "\"IntervalTier\"") + " \n";
    out += "        name = " + quoted(tier.name) + " \n";
    out += "        xmin = " + format_double(xmin) + " \n        xmax = " + format_double(xmax) + " \n";
    const std::string items = tier.is_point_tier ? "points" : "intervals";
    out += "        " + items + ": size = " + std::to_string(tier.intervals.size()) + " \n";
    for (std::size_t i = 0; i < tier.intervals.size(); ++i) {
      const auto& v = tier.intervals[i];
      out += "        " + items + " [" + std::to_string(i + 1) + "]:\n";
      if (tier.is_point_tier) {
        out += "            number = " + format_double(v.start) + " \n";
        out += "            mark = " + quoted(v.label) + " \n";
      } else {
        out += "            xmin = " + format_double(v.start) + " \n";
        out += "            xmax = " + format_double(v.end) + " \n";
        out += "            text = " + quoted(v.label) + " \n";
      }
    }
  }
  return out;
}

void write_textgrid(const std::string& path, const std::vector<LabelTier>& tiers, double xmin,
                    double xmax) {
  write_file_atomically(path, format_textgrid(tiers, xmin, xmax));
}

namespace {

std::string lower(std::string s) {
  for (auto& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

}  // namespace

PhonemeTrack phone_tier(const std::vector<LabelTier>& tiers, const std::string& source,
                        const std::string& speaker) {
  const LabelTier* found = nullptr;
  for (const auto& tier : tiers) {
    const std::string name = lower(tier.name);
    const bool match = speaker.empty()
                           ? name == "phones" || ends_with(name, " - phones")
                           : name == lower(speaker) + " - phones";
    if (match) {
      found = &tier;
      break;
    }
  }
  if (!found) {
    std::string names;
    // Tier names come from the file: a line break in one must not split the message.
    for (const auto& tier : tiers)
      names += (names.empty() ? "'" : ", '") + text_detail::printable(tier.name) + "'";
    throw InvalidArgument(source + ": no " +
                          (speaker.empty() ? std::string("'phones'") : "'" + speaker + " - phones'") +
                          " tier (tiers: " + (names.empty() ? "none" : names) + ")");
  }
  if (found->is_point_tier)
    throw InvalidArgument(source + ": tier '" + text_detail::printable(found->name) +
                          "' is a point tier, expected intervals");
  PhonemeTrack track;
  track.intervals = found->intervals;
  track.source = source + " (tier " + found->name + ")";
  return track;
}

PhonemeTrack read_textgrid_phones(const std::string& path, const std::string& speaker) {
  return phone_tier(read_textgrid(path), path, speaker);
}

}  // namespace fetrans
