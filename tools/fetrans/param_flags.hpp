#pragma once
// Command-line flags and JSON config files from the library's parameter declarations.
//
// Each parameter of a *Params struct becomes one flag, spelled with dashes
// (batch_size -> --batch-size), whose help shows the description, the default and the range.
// Booleans are flags with a --no- form. A command may also take `--config FILE.json`, a flat
// object of parameter names; the flags given on the command line override the file, whatever
// their order.

#include <CLI/CLI.hpp>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "fetrans/core/params.hpp"

namespace fetrans::cli {

class ParamFlags {
 public:
  /// Adds one flag per parameter of `params` to `cmd`, under the help heading `group`.
  /// `params` must outlive this object; it receives the values in apply().
  template <class Params>
  void add(CLI::App* cmd, Params& params, const std::string& group) {
    for (auto& entry : param_entries(params)) add_entry(cmd, std::move(entry), group);
  }

  /// Values to start from before the config file and the flags (a flat object of parameter
  /// names, e.g. the effective configuration a checkpoint stored); `source` names it in errors.
  void set_base(const nlohmann::json& values, const std::string& source);

  /// Adds `--config FILE.json` to `cmd`.
  void add_config_option(CLI::App* cmd);

  /// After parsing: applies the base values, the config file (if one was given), then the flags. Throws
  /// InvalidArgument naming the flag or the file and key; IoError / ParseError for the file.
  void apply();

  /// Every parameter and its current value, in declaration order.
  nlohmann::ordered_json effective() const;

  /// The flag spelling of a parameter name.
  static std::string flag_name(const std::string& param_name);

 private:
  void add_entry(CLI::App* cmd, ParamEntry entry, const std::string& group);
  /// Every entry called `name` (several when structs share the name).
  std::vector<ParamEntry*> find(const std::string& name);
  void apply_object(const nlohmann::json& config, const std::string& source);

  std::vector<ParamEntry> entries_;
  std::vector<std::pair<std::string, std::string>> given_;  // (parameter, text) in flag order
  std::string config_path_;
  nlohmann::json base_;
  std::string base_source_;
};

/// Reads a JSON file; ParseError with the line on malformed JSON, IoError when unreadable.
nlohmann::json read_json_file(const std::string& path);

}  // namespace fetrans::cli
