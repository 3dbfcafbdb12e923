#include "inference/model_file.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/error.h"

namespace swoop {

std::string default_model_dir() {
  if (const char* env = std::getenv("SWOOP_MODEL_DIR"); env && *env) return env;
  return SWOOP_DEFAULT_MODEL_DIR;
}

std::string read_model_file(const std::string& path) {
  if (!std::filesystem::is_regular_file(path)) throw Error(ErrorCode::file_not_found, path + ": no such file");
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  if (!in) throw Error(ErrorCode::unreadable_file, path + ": cannot be read");
  return text.str();
}

}  // namespace swoop
