#pragma once
// A configuration struct's fields in one table: key, unit, description, bound and member. The table reads a JSON
// section onto the struct (unknown keys and values out of bounds are errors naming the key), writes the struct back,
// and describes every field for `swoop config --defaults` and the help text; a nested section is a table of its
// own. Each library owns its config struct and its table, so a setting is spelt, and its default given, once.
// A table lives as long as the program (a function-local static): sections and choices refer to theirs.

#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "core/enum_names.h"
#include "core/error.h"

namespace swoop {

// What a number must satisfy; the description says it.
enum class Bound { any, positive, non_negative, at_least_one, fraction };

std::string bound_text(Bound bound);        // "> 0", ">= 0", ">= 1", "0..1"; empty for any
bool satisfies(double value, Bound bound);  // NaN satisfies none but `any`

[[noreturn]] void config_error(const std::string& where, const std::string& problem);

// How one C++ type is written to JSON and read back; `read` throws std::invalid_argument saying what the value
// must be. Scalars and strings here; Eigen vectors in geometry/config_values.h.
template <class T, class = void>
struct ConfigValue;

// A float written as the shortest decimal that reads back to it (0.3, not 0.30000001192092896).
double shortest_double(float value);

template <class T>
struct ConfigValue<T, std::enable_if_t<std::is_floating_point_v<T>>> {
  static nlohmann::json write(T v) {
    if constexpr (std::is_same_v<T, float>) return shortest_double(v);
    return static_cast<double>(v);
  }
  static T read(const nlohmann::json& j) {
    if (!j.is_number()) throw std::invalid_argument("must be a number");
    const auto v = static_cast<T>(j.get<double>());
    if (!std::isfinite(v)) throw std::invalid_argument("is out of range");  // 1e300 as a float
    return v;
  }
};

template <class T>
struct ConfigValue<T, std::enable_if_t<std::is_integral_v<T> && !std::is_same_v<T, bool>>> {
  static nlohmann::json write(T v) { return v; }
  static T read(const nlohmann::json& j) {
    if (!j.is_number_integer()) throw std::invalid_argument("must be an integer");
    // nlohmann would wrap a number the type cannot hold (2^32 + 1 as an int is 1): refused instead.
    if (j.is_number_unsigned() ? j.get<std::uint64_t>() > static_cast<std::uint64_t>(std::numeric_limits<T>::max())
                               : j.get<std::int64_t>() < static_cast<std::int64_t>(std::numeric_limits<T>::min())) {
      throw std::invalid_argument(j.is_number_unsigned() || !std::is_unsigned_v<T> ? "is out of range"
                                                                                   : "must not be negative");
    }
    return j.get<T>();
  }
};

template <>
struct ConfigValue<bool> {
  static nlohmann::json write(bool v) { return v; }
  static bool read(const nlohmann::json& j) {
    if (!j.is_boolean()) throw std::invalid_argument("must be true or false");
    return j.get<bool>();
  }
};

template <>
struct ConfigValue<std::string> {
  static nlohmann::json write(const std::string& v) { return v; }
  static std::string read(const nlohmann::json& j) {
    if (!j.is_string()) throw std::invalid_argument("must be a string");
    return j.get<std::string>();
  }
};

template <class Config>
struct ConfigField {
  std::string key;
  std::function<nlohmann::json(const Config&)> get;
  // {"value", "unit", "description"} for a value, {"description", "section": {...}} for a section
  std::function<nlohmann::json(const Config&)> describe;
  std::function<void(Config&, const nlohmann::json&, const std::string& where)> set;
};

template <class Config>
class ConfigTable {
 public:
  // `access` is a member pointer or a function from Config& to the member (for members of members).
  template <class Access>
  ConfigTable& value(std::string key, std::string unit, std::string description, Access access,
                     Bound bound = Bound::any) {
    using T = std::remove_cv_t<std::remove_reference_t<std::invoke_result_t<Access&, Config&>>>;
    if (!bound_text(bound).empty()) description += " (" + bound_text(bound) + ")";
    return custom(
        std::move(key), std::move(unit), std::move(description),
        [access](const Config& c) { return ConfigValue<T>::write(std::invoke(access, c)); },
        [access, bound](Config& c, const nlohmann::json& j) {
          const T v = ConfigValue<T>::read(j);
          if constexpr (std::is_arithmetic_v<T> && !std::is_same_v<T, bool>) {
            if (!satisfies(static_cast<double>(v), bound)) throw std::invalid_argument("must be " + bound_text(bound));
          }
          std::invoke(access, c) = v;
        });
  }

  template <class Access, class Enum, std::size_t N>
  ConfigTable& choice(std::string key, const EnumNames<Enum, N>& names, std::string description, Access access) {
    return custom(
        std::move(key), "", description + " (" + names.list() + ")",
        [access, &names](const Config& c) { return nlohmann::json(names.name(std::invoke(access, c))); },
        [access, &names](Config& c, const nlohmann::json& j) {
          std::invoke(access, c) = names.parse(ConfigValue<std::string>::read(j));
        });
  }

  // A value of a type with no ConfigValue (an angle shown in degrees, a matrix): `read` throws
  // std::invalid_argument saying what the value must be.
  ConfigTable& custom(std::string key, std::string unit, std::string description,
                      std::function<nlohmann::json(const Config&)> write,
                      std::function<void(Config&, const nlohmann::json&)> read) {
    auto describe = [write, unit = std::move(unit), description = std::move(description)](const Config& c) {
      return nlohmann::json{{"value", write(c)}, {"unit", unit}, {"description", description}};
    };
    auto set = [read = std::move(read), key](Config& c, const nlohmann::json& j, const std::string& where) {
      try {
        read(c, j);
      } catch (const std::invalid_argument& e) {
        config_error(where, "'" + key + "' " + e.what());
      }
    };
    return add({std::move(key), std::move(write), std::move(describe), std::move(set)});
  }

  // `table` is referred to, not copied: it must outlive this one.
  template <class Access, class Sub>
  ConfigTable& section(std::string key, const ConfigTable<Sub>& table, std::string description, Access access) {
    return add(
        {key, [access, &table](const Config& c) { return table.to_json(std::invoke(access, c)); },
         [access, &table, description](const Config& c) {
           return nlohmann::json{{"description", description}, {"section", table.describe(std::invoke(access, c))}};
         },
         [access, &table, key](Config& c, const nlohmann::json& j, const std::string& where) {
           table.read(j, std::invoke(access, c), where + ": " + key);
         }});
  }

  // A rule between fields, run after a section is read: throws std::invalid_argument with the problem.
  ConfigTable& check(std::function<void(const Config&)> rule) {
    checks_.push_back(std::move(rule));
    return *this;
  }

  // Sets the keys the section holds, keeps the others. Throws swoop::Error(invalid_config) naming `where`.
  void read(const nlohmann::json& section, Config& config, const std::string& where) const {
    if (!section.is_object()) config_error(where, "must be a JSON object");
    for (const auto& [key, j] : section.items()) field(key, where).set(config, j, where);
    for (const auto& rule : checks_) {
      try {
        rule(config);
      } catch (const std::invalid_argument& e) {
        config_error(where, e.what());
      }
    }
  }

  Config from_json(const nlohmann::json& section, const std::string& where, Config config = {}) const {
    read(section, config, where);
    return config;
  }

  nlohmann::json to_json(const Config& config) const {
    nlohmann::json out = nlohmann::json::object();
    for (const auto& f : fields_) out[f.key] = f.get(config);
    return out;
  }

  // Every field, in table order, as [{"key", ...describe's fields}].
  nlohmann::json describe(const Config& config) const {
    nlohmann::json out = nlohmann::json::array();
    for (const auto& f : fields_) {
      nlohmann::json entry = f.describe(config);
      entry["key"] = f.key;
      out.push_back(std::move(entry));
    }
    return out;
  }

 private:
  ConfigTable& add(ConfigField<Config> field) {
    // Two fields under one key would read the first and write both: a mistake in the table, found when it is built.
    for (const auto& f : fields_) {
      if (f.key == field.key) throw std::logic_error("configuration table: key '" + field.key + "' twice");
    }
    fields_.push_back(std::move(field));
    return *this;
  }

  const ConfigField<Config>& field(const std::string& key, const std::string& where) const {
    for (const auto& f : fields_) {
      if (f.key == key) return f;
    }
    config_error(where, "unknown key '" + key + "'");
  }

  std::vector<ConfigField<Config>> fields_;
  std::vector<std::function<void(const Config&)>> checks_;
};

// A described table (ConfigTable::describe) as JSON with a comment above each key: the description and the
// unit. swoop reads it back (its config reader allows comments).
std::string commented_json(const nlohmann::json& described);

// The entry of a dotted path ("vision.smoothing.mode") in a described table; null when there is none.
const nlohmann::json* find_setting(const nlohmann::json& described, const std::string& path);

}  // namespace swoop
