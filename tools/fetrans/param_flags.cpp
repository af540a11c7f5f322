#include "param_flags.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

namespace fetrans::cli {

namespace {

const char* type_label(ParamKind kind) {
  switch (kind) {
    case ParamKind::Bool: return "";
    case ParamKind::Integer: return "INT";
    case ParamKind::Real: return "FLOAT";
    case ParamKind::Text: return "TEXT";
  }
  return "";
}

}  // namespace

std::string ParamFlags::flag_name(const std::string& param_name) {
  std::string flag = "--" + param_name;
  std::replace(flag.begin(), flag.end(), '_', '-');
  return flag;
}

void ParamFlags::add_entry(CLI::App* cmd, ParamEntry entry, const std::string& group) {
  if (!find(entry.name).empty()) {  // already a flag: it will set this struct's field too
    entries_.push_back(std::move(entry));
    return;
  }
  std::string help = entry.description + " [default: " + entry.default_text;
  if (!entry.range_text.empty()) help += "; " + entry.range_text;
  help += "]";
  const std::string name = entry.name;
  const std::string flag = flag_name(name);
  CLI::Option* option;
  if (entry.kind == ParamKind::Bool) {
    const std::string negated = "--no-" + flag.substr(2);
    option = cmd->add_flag_function(
        flag + ",!" + negated,
        [this, name](std::int64_t count) { given_.emplace_back(name, count > 0 ? "true" : "false"); },
        help);
  } else {
    option = cmd->add_option_function<std::string>(
        flag, [this, name](const std::string& text) { given_.emplace_back(name, text); }, help);
    option->type_name(type_label(entry.kind));
  }
  option->group(group);
  entries_.push_back(std::move(entry));
}

void ParamFlags::add_config_option(CLI::App* cmd) {
  cmd->add_option("--config", config_path_,
                  "JSON file of parameter values (flags on the command line override it)")
      ->type_name("FILE.json");
}

std::vector<ParamEntry*> ParamFlags::find(const std::string& name) {
  std::vector<ParamEntry*> found;
  for (auto& entry : entries_)
    if (entry.name == name) found.push_back(&entry);
  return found;
}

void ParamFlags::set_base(const nlohmann::json& values, const std::string& source) {
  base_ = values;
  base_source_ = source;
}

void ParamFlags::apply_object(const nlohmann::json& config, const std::string& source) {
  if (!config.is_object())
    throw InvalidArgument(source + ": expected a JSON object of parameters, got " + config.dump());
  for (auto it = config.begin(); it != config.end(); ++it) {
    const auto entries = find(it.key());
    if (entries.empty()) throw InvalidArgument(source + ": unknown parameter '" + it.key() + "' for this command");
    try {
      for (ParamEntry* entry : entries) entry->set_json(*it);
    } catch (const InvalidArgument& e) {
      throw InvalidArgument(source + ": " + e.what());
    }
  }
}

void ParamFlags::apply() {
  if (!base_source_.empty()) apply_object(base_, base_source_);
  if (!config_path_.empty()) apply_object(read_json_file(config_path_), config_path_);
  for (const auto& [name, text] : given_) {
    try {
      for (ParamEntry* entry : find(name)) entry->set_text(text);
    } catch (const InvalidArgument& e) {
      throw InvalidArgument(flag_name(name) + ": " + e.what());
    }
  }
}

nlohmann::ordered_json ParamFlags::effective() const {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  for (const auto& entry : entries_)
    if (!j.contains(entry.name)) j[entry.name] = entry.get_json();
  return j;
}

nlohmann::json read_json_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError(path, std::string("cannot open: ") + std::strerror(errno));
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    // Byte offsets are 1-based in nlohmann's errors; report the line a user can find.
    const auto upto = std::min<std::size_t>(e.byte, text.size());
    const auto line = 1 + std::count(text.begin(), text.begin() + static_cast<long>(upto), '\n');
    throw ParseError(path, ParseError::Line{line}, "invalid JSON");
  }
}

}  // namespace fetrans::cli
