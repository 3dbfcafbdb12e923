#include "vision/view_token.h"

#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <random>

#include "core/error.h"
#include "foxglove/foxglove_protocol.h"

namespace swoop {

namespace {

std::string random_token() {
  static constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789-_";
  std::random_device entropy;  // the kernel's (getrandom) on Linux
  std::uniform_int_distribution<int> pick(0, 63);
  std::string token;
  for (int i = 0; i < 32; ++i) token.push_back(kAlphabet[pick(entropy)]);
  return token;
}

}  // namespace

ViewToken load_or_make_view_token(const std::string& path) {
  if (!std::filesystem::exists(path)) {
    const std::string token = random_token();
    const mode_t before = ::umask(077);  // created readable by its owner only
    std::ofstream out(path);
    ::umask(before);
    out << token << "\n";
    if (!out.flush()) throw Error(ErrorCode::unreadable_file, path + ": cannot write the view's token");
    return {token, true};
  }
  std::ifstream in(path);
  std::string token;
  if (!in || !std::getline(in, token)) throw Error(ErrorCode::unreadable_file, path + ": cannot read a view token");
  try {
    check_view_token(token);
  } catch (const Error& e) {
    throw Error(ErrorCode::invalid_config, path + ": " + e.what());
  }
  return {token, false};
}

}  // namespace swoop
