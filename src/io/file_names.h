#pragma once
// What a file's name says about its format.

#include <cctype>
#include <filesystem>
#include <string>

namespace swoop {

// ".pcd" for "scan.PCD": the extension, lower case, with its dot; empty without one.
inline std::string lowercase_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

}  // namespace swoop
