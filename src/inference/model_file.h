#pragma once
// Where model weights are, and reading them whole.

#include <string>

namespace swoop {

// $SWOOP_MODEL_DIR if set, else the folder configured at build time (SWOOP_MODEL_DIR, by default
// ../shared/models beside the sources).
std::string default_model_dir();
// The whole file; throws swoop::Error(file_not_found / unreadable_file).
std::string read_model_file(const std::string& path);

}  // namespace swoop
