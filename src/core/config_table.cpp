#include "core/config_table.h"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace swoop {

using nlohmann::json;

std::string bound_text(Bound bound) {
  switch (bound) {
    case Bound::positive:
      return "> 0";
    case Bound::non_negative:
      return ">= 0";
    case Bound::at_least_one:
      return ">= 1";
    case Bound::fraction:
      return "0..1";
    case Bound::any:
      break;
  }
  return "";
}

bool satisfies(double v, Bound bound) {
  switch (bound) {
    case Bound::positive:
      return v > 0.0;
    case Bound::non_negative:
      return v >= 0.0;
    case Bound::at_least_one:
      return v >= 1.0;
    case Bound::fraction:
      return v >= 0.0 && v <= 1.0;
    case Bound::any:
      break;
  }
  return true;
}

void config_error(const std::string& where, const std::string& problem) {
  throw Error(ErrorCode::invalid_config, where + ": " + problem);
}

double shortest_double(float value) {
  char text[32];
  const auto end = std::to_chars(text, text + sizeof text - 1, value).ptr;
  *end = '\0';
  return std::strtod(text, nullptr);
}

namespace {

// Arrays on one line with a space after each comma, as a person writes them.
std::string compact(const json& j) {
  if (!j.is_array()) return j.dump();
  std::string out = "[";
  for (std::size_t i = 0; i < j.size(); ++i) out += (i ? ", " : "") + compact(j[i]);
  return out + "]";
}

void write_section(std::ostringstream& out, const json& described, int depth) {
  const std::string indent(2 * static_cast<std::size_t>(depth), ' ');
  out << "{\n";
  for (std::size_t i = 0; i < described.size(); ++i) {
    const json& entry = described[i];
    const std::string unit = entry.value("unit", "");
    out << indent << "  // " << entry.at("description").get<std::string>() << (unit.empty() ? "" : " [" + unit + "]")
        << "\n"
        << indent << "  " << json(entry.at("key")).dump() << ": ";
    if (entry.contains("section")) {
      write_section(out, entry.at("section"), depth + 1);
    } else {
      out << compact(entry.at("value"));
    }
    out << (i + 1 < described.size() ? ",\n" : "\n");
  }
  out << indent << "}";
}

}  // namespace

std::string commented_json(const json& described) {
  std::ostringstream out;
  write_section(out, described, 0);
  out << "\n";
  return out.str();
}

const json* find_setting(const json& described, const std::string& path) {
  const json* section = &described;
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = path.find('.', start);
    const std::string key = path.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    const json* entry = nullptr;
    for (const json& e : *section) {
      if (e.at("key") == key) entry = &e;
    }
    if (entry == nullptr) return nullptr;
    if (dot == std::string::npos) return entry;
    if (!entry->contains("section")) return nullptr;
    section = &entry->at("section");
    start = dot + 1;
  }
}

}  // namespace swoop
