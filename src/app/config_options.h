#pragma once
// The configuration on the command line: --config FILE, --set section.key=value, and the flags that stand for
// one setting each (--smoothing is vision.smoothing.mode). The file is read once, then the command line's
// settings over it; a flag's help is its setting's description and default, from the setting's table.

#include <CLI/CLI.hpp>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "vision/vision_config.h"

namespace swoop::app {

class ConfigOptions {
 public:
  // The file's settings, then the command line's. Throws swoop::Error: invalid_config for a value a setting
  // refuses, invalid_argument for a --set that names no setting, and read_json_file's errors.
  SwoopConfig load() const;

  // What a flag's text becomes as the setting's value: JSON where it parses (0.5, true, [0, 0, 1]), a string
  // otherwise.
  using Convert = std::function<nlohmann::json(const std::string&)>;
  void given(std::string path, std::string text, Convert convert);
  bool gives(const std::string& path) const;  // a flag for `path` was given

  std::string file;
  std::vector<std::string> assignments;  // --set, as given

 private:
  struct Given {
    std::string path, text;
    Convert convert;
  };
  std::vector<Given> given_;
};

nlohmann::json json_or_string(const std::string& text);
nlohmann::json seconds_from_milliseconds(const std::string& text);  // throws swoop::Error(invalid_argument)

// --config and --set.
void add_config_options(CLI::App* cmd, ConfigOptions& options, const std::string& file_help);
// `flag VALUE` sets `path`. `unit_note` names the flag's own unit where it is not the setting's ("ms").
void add_setting_option(CLI::App* cmd, ConfigOptions& options, const std::string& flag, const std::string& path,
                        ConfigOptions::Convert convert = json_or_string, const std::string& unit_note = "");
// `flag` alone sets the true-or-false setting `path` to true.
void add_setting_switch(CLI::App* cmd, ConfigOptions& options, const std::string& flag, const std::string& path);

}  // namespace swoop::app
