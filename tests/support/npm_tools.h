#pragma once
// The npm packages the tests check our formats and protocols against
// (tests/npm: official client libraries, test-time only), installed by
// scripts/test.sh. A test that needs them skips, naming the folder, when they
// are missing.

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <array>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace swoop::test {

inline std::filesystem::path npm_tools_dir() { return std::filesystem::path(SWOOP_SOURCE_DIR) / "tests" / "npm"; }

#define SWOOP_SKIP_WITHOUT_NPM_TOOLS()                                                              \
  do {                                                                                              \
    if (!std::filesystem::exists(::swoop::test::npm_tools_dir() / "node_modules")) {                \
      GTEST_SKIP() << "npm test tools not installed in " << ::swoop::test::npm_tools_dir().string() \
                   << "/node_modules (scripts/test.sh installs them: npm ci there)";                \
    }                                                                                               \
  } while (false)

// A position as the official readers print it: {"x", "y", "z"}, metres.
inline Eigen::Vector3d xyz_of(const nlohmann::json& p) {
  return {p["x"].get<double>(), p["y"].get<double>(), p["z"].get<double>()};
}

struct CommandResult {
  int status = -1;
  std::string output;  // stdout
};

// Runs `node SCRIPT ARGUMENTS...` from the tools folder; stderr goes to the test log.
inline CommandResult run_node(const std::string& script, const std::vector<std::string>& arguments) {
  std::string command = "cd '" + npm_tools_dir().string() + "' && node '" + script + "'";
  for (const std::string& a : arguments) command += " '" + a + "'";
  CommandResult result;
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  if (!pipe) return result;
  std::array<char, 4096> buffer{};
  while (std::size_t n = std::fread(buffer.data(), 1, buffer.size(), pipe.get()))
    result.output.append(buffer.data(), n);
  result.status = pclose(pipe.release());
  return result;
}

}  // namespace swoop::test
