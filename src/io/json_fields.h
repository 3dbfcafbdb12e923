#pragma once
// Typed reads of the fields of JSON files that are not configuration tables (intrinsics, poses: alternative
// keys, layouts that depend on which keys are present); every failure is a swoop::Error(invalid_config) naming
// the file and the key.

#include <initializer_list>
#include <nlohmann/json.hpp>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/config_table.h"
#include "core/error.h"

namespace swoop::json_fields {

using nlohmann::json;

[[noreturn]] inline void fail(const std::string& source, const std::string& problem) {
  throw Error(ErrorCode::invalid_config, source + ": " + problem);
}

// The value at `key`, read as ConfigValue<T> reads a configuration's values (the same types, ranges and words).
template <class T>
T value_at(const json& j, const std::string& key, const std::string& source) {
  if (!j.contains(key)) fail(source, "missing '" + key + "'");
  try {
    return ConfigValue<T>::read(j[key]);
  } catch (const std::invalid_argument& e) {
    fail(source, "'" + key + "' " + e.what());
  }
}

inline double number(const json& j, const std::string& key, const std::string& source) {
  return value_at<double>(j, key, source);
}
inline int integer(const json& j, const std::string& key, const std::string& source) {
  return value_at<int>(j, key, source);
}
inline std::string text(const json& j, const std::string& key, const std::string& source) {
  return value_at<std::string>(j, key, source);
}

inline std::vector<double> numbers(const json& j, const std::string& key, std::size_t count,
                                   const std::string& source) {
  const json& a = j[key];
  if (!a.is_array() || a.size() != count) fail(source, "'" + key + "' must be an array of " + std::to_string(count));
  std::vector<double> out;
  for (const json& v : a) {
    try {
      out.push_back(ConfigValue<double>::read(v));
    } catch (const std::invalid_argument&) {
      fail(source, "'" + key + "' must hold numbers only");
    }
  }
  return out;
}

inline const char* first_of(const json& j, std::initializer_list<const char*> keys) {
  for (const char* k : keys) {
    if (j.contains(k)) return k;
  }
  return nullptr;
}

inline void reject_unknown(const json& section, const std::set<std::string>& known, const std::string& where) {
  if (!section.is_object()) fail(where, "must be a JSON object");
  for (const auto& [key, value] : section.items()) {
    if (!known.count(key)) fail(where, "unknown key '" + key + "'");
  }
}

// Applies `parse(name)` to an enum field, reporting what the parser rejects.
template <class Parse>
auto enum_field(const json& j, const std::string& key, const std::string& source, Parse&& parse) {
  try {
    return parse(text(j, key, source));
  } catch (const std::invalid_argument& e) {
    fail(source, e.what());
  }
}

}  // namespace swoop::json_fields
