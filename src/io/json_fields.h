#pragma once
// Typed reads of JSON configuration fields; every failure is a
// swoop::Error(invalid_config) naming the file, the section and the key.

#include <Eigen/Core>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/error.h"

namespace swoop::json_fields {

using nlohmann::json;

[[noreturn]] inline void fail(const std::string& source, const std::string& problem) {
  throw Error(ErrorCode::invalid_config, source + ": " + problem);
}

inline double number(const json& j, const std::string& key, const std::string& source) {
  if (!j.contains(key)) fail(source, "missing '" + key + "'");
  if (!j[key].is_number()) fail(source, "'" + key + "' must be a number");
  return j[key].get<double>();
}

inline int integer(const json& j, const std::string& key, const std::string& source) {
  if (!j.contains(key)) fail(source, "missing '" + key + "'");
  if (!j[key].is_number_integer()) fail(source, "'" + key + "' must be an integer");
  return j[key].get<int>();
}

inline std::string text(const json& j, const std::string& key, const std::string& source) {
  if (!j[key].is_string()) fail(source, "'" + key + "' must be a string");
  return j[key].get<std::string>();
}

inline bool boolean(const json& j, const std::string& key, const std::string& source) {
  if (!j[key].is_boolean()) fail(source, "'" + key + "' must be true or false");
  return j[key].get<bool>();
}

inline std::vector<double> numbers(const json& j, const std::string& key, std::size_t count,
                                   const std::string& source) {
  const json& a = j[key];
  if (!a.is_array() || a.size() != count) fail(source, "'" + key + "' must be an array of " + std::to_string(count));
  std::vector<double> out;
  for (const json& v : a) {
    if (!v.is_number()) fail(source, "'" + key + "' must hold numbers only");
    out.push_back(v.get<double>());
  }
  return out;
}

inline Eigen::Vector3d vector3(const json& j, const std::string& key, const std::string& source) {
  const auto v = numbers(j, key, 3, source);
  return {v[0], v[1], v[2]};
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
