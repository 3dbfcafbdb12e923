#include "app/config_options.h"

#include "core/error.h"
#include "io/json_config.h"

namespace swoop::app {

using nlohmann::json;

namespace {

const json& described_defaults() {
  static const json described = swoop_config_fields().describe(SwoopConfig{});
  return described;
}

// The setting's entry in the described defaults. Throws swoop::Error(invalid_argument) when there is none.
const json& setting(const std::string& path, const std::string& given_as) {
  const json* entry = find_setting(described_defaults(), path);
  if (entry == nullptr || entry->contains("section")) {
    throw Error(ErrorCode::invalid_argument,
                given_as + ": no setting '" + path + "' (swoop config --defaults lists every one)");
  }
  return *entry;
}

std::string help_of(const std::string& path, const std::string& unit_note) {
  const json& entry = setting(path, "the flag of " + path);
  const std::string unit = entry.at("unit").get<std::string>();
  std::string value = entry.at("value").dump();
  if (value == "\"\"") value = "none";
  return entry.at("description").get<std::string>() + (unit_note.empty() ? "" : ", in " + unit_note) + " (" + path +
         "; default " + value + (unit.empty() ? "" : " " + unit) + ")";
}

json::json_pointer pointer_of(const std::string& path) {
  std::string pointer = "/" + path;
  for (char& c : pointer) {
    if (c == '.') c = '/';
  }
  return json::json_pointer(pointer);
}

}  // namespace

json json_or_string(const std::string& text) {
  try {
    return json::parse(text);
  } catch (const json::exception&) {
    return text;
  }
}

json seconds_from_milliseconds(const std::string& text) {
  try {
    std::size_t used = 0;
    const double ms = std::stod(text, &used);
    if (used == text.size()) return ms / 1000.0;
  } catch (const std::exception&) {
  }
  throw Error(ErrorCode::invalid_argument, "'" + text + "' is not a number of milliseconds");
}

void ConfigOptions::given(std::string path, std::string text, Convert convert) {
  given_.push_back({std::move(path), std::move(text), std::move(convert)});
}

bool ConfigOptions::gives(const std::string& path) const {
  for (const Given& g : given_) {
    if (g.path == path) return true;
  }
  return false;
}

SwoopConfig ConfigOptions::load() const {
  json overrides = json::object();
  for (const Given& g : given_) overrides[pointer_of(g.path)] = g.convert(g.text);
  for (const std::string& assignment : assignments) {
    const auto equals = assignment.find('=');
    if (equals == std::string::npos) {
      throw Error(ErrorCode::invalid_argument, "--set " + assignment + ": expected section.key=value");
    }
    const std::string path = assignment.substr(0, equals);
    setting(path, "--set " + assignment);
    overrides[pointer_of(path)] = json_or_string(assignment.substr(equals + 1));
  }
  // One document, read once: a rule between two settings (a CURVE key and its clients) may take one from the
  // file and the other from the command line.
  json settings = file.empty() ? json::object() : read_json_file(file);
  if (!settings.is_object()) return swoop_config_from_json(settings, file);
  settings.merge_patch(overrides);
  const std::string source = file.empty()        ? "the command line"
                             : overrides.empty() ? file
                                                 : file + " with the command line's settings";
  return swoop_config_from_json(settings, source);
}

void add_config_options(CLI::App* cmd, ConfigOptions& o, const std::string& file_help) {
  cmd->add_option("--config", o.file, file_help);
  cmd->add_option("--set", o.assignments,
                  "section.key=value over the file's (repeatable; swoop config --defaults lists every setting)");
}

void add_setting_option(CLI::App* cmd, ConfigOptions& o, const std::string& flag, const std::string& path,
                        ConfigOptions::Convert convert, const std::string& unit_note) {
  cmd->add_option_function<std::string>(
      flag, [&o, path, convert](const std::string& text) { o.given(path, text, convert); }, help_of(path, unit_note));
}

void add_setting_switch(CLI::App* cmd, ConfigOptions& o, const std::string& flag, const std::string& path) {
  cmd->add_flag_callback(
      flag, [&o, path] { o.given(path, "true", json_or_string); }, help_of(path, ""));
}

}  // namespace swoop::app
