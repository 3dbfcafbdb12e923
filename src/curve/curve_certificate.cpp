#include "curve/curve_certificate.h"

#include <sys/stat.h>
#include <zmq.h>

#include <array>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <regex>

#include "core/error.h"

namespace swoop {

namespace {

constexpr std::size_t kZ85KeyChars = 40;

bool valid_key(const std::string& z85) { return curve_key_bytes(z85).has_value(); }

std::string generated_line() {
  const std::time_t now = std::time(nullptr);
  char when[32] = {};
  std::strftime(when, sizeof when, "%Y-%m-%d %H:%M:%S", std::localtime(&now));
  return std::string("#   ****  Generated on ") + when + " by swoop  ****\n";
}

void write_file(const std::string& path, const std::string& text, std::filesystem::perms perms) {
  std::ofstream out(path);
  out << text;
  if (!out) throw Error(ErrorCode::unreadable_file, path + ": cannot write");
  out.close();
  std::filesystem::permissions(path, perms);
}

}  // namespace

std::optional<std::string> curve_key_bytes(const std::string& z85) {
  std::array<std::uint8_t, 32> bytes{};
  if (z85.size() != kZ85KeyChars || zmq_z85_decode(bytes.data(), z85.c_str()) == nullptr) return std::nullopt;
  return std::string(reinterpret_cast<const char*>(bytes.data()), bytes.size());
}

CurveKeys generate_curve_keys() {
  char public_key[kZ85KeyChars + 1] = {}, secret_key[kZ85KeyChars + 1] = {};
  if (zmq_curve_keypair(public_key, secret_key) != 0) {
    throw Error(ErrorCode::socket_error, std::string("no CURVE key pair: ") + zmq_strerror(zmq_errno()));
  }
  return {public_key, secret_key};
}

std::pair<std::string, std::string> write_curve_certificates(const std::string& dir, const std::string& name,
                                                             const CurveKeys& keys) {
  const std::string public_path = (std::filesystem::path(dir) / (name + ".key")).string();
  const std::string secret_path = public_path + "_secret";
  const std::string body = "\nmetadata\ncurve\n    public-key = \"" + keys.public_key + "\"\n";
  write_file(public_path,
             generated_line() +
                 "#   ZeroMQ CURVE Public Certificate\n"
                 "#   Exchange securely, or use a secure mechanism to verify the contents\n"
                 "#   of this file after exchange. Store public certificates in your home\n"
                 "#   directory, in the .curve subdirectory.\n" +
                 body,
             std::filesystem::perms::owner_read | std::filesystem::perms::owner_write |
                 std::filesystem::perms::group_read | std::filesystem::perms::others_read);
  write_file(secret_path,
             generated_line() +
                 "#   ZeroMQ CURVE **Secret** Certificate\n"
                 "#   DO NOT PROVIDE THIS FILE TO OTHER USERS nor change its permissions.\n" +
                 body + "    secret-key = \"" + keys.secret_key + "\"\n",
             std::filesystem::perms::owner_read | std::filesystem::perms::owner_write);
  return {public_path, secret_path};
}

CurveKeys read_curve_certificate(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Error(ErrorCode::file_not_found, path + ": no such certificate");
  static const std::regex entry(R"re(^\s+(public-key|secret-key)\s*=\s*"([^"]*)"\s*$)re");
  CurveKeys keys;
  std::string line;
  while (std::getline(in, line)) {
    std::smatch m;
    if (!std::regex_match(line, m, entry)) continue;
    (m[1] == "public-key" ? keys.public_key : keys.secret_key) = m[2];
  }
  if (!valid_key(keys.public_key)) throw Error(ErrorCode::corrupt_payload, path + ": no valid public-key");
  if (!keys.secret_key.empty() && !valid_key(keys.secret_key)) {
    throw Error(ErrorCode::corrupt_payload, path + ": its secret-key is not a Z85 CURVE key");
  }
  return keys;
}

}  // namespace swoop
