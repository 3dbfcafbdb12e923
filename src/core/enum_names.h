#pragma once
// Names of an enum's values, both ways, from one table per enum.

#include <array>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>

namespace swoop {

template <class Enum, std::size_t N>
struct EnumNames {
  std::array<std::pair<Enum, std::string_view>, N> entries;
  std::string_view what;  // "distortion model", for the error message

  std::string name(Enum value) const {
    for (const auto& [v, n] : entries) {
      if (v == value) return std::string(n);
    }
    return "unknown";
  }

  // "a, b or c"
  std::string list() const {
    std::string names;
    for (std::size_t i = 0; i < N; ++i) {
      names += (i == 0 ? "" : i + 1 == N ? " or " : ", ") + std::string(entries[i].second);
    }
    return names;
  }

  // Throws std::invalid_argument listing the accepted names.
  Enum parse(const std::string& text) const {
    for (const auto& [v, n] : entries) {
      if (n == text) return v;
    }
    throw std::invalid_argument("unknown " + std::string(what) + " '" + text + "' (expected " + list() + ")");
  }
};

}  // namespace swoop
