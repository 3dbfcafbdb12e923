#pragma once
// Where the real recordings are, and the skip that names the path when they are absent.

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <functional>
#include <random>
#include <span>
#include <string>

#include "cloud/point_cloud.h"
#include "core/error.h"

namespace swoop::test {

inline std::string data_dir() {
  if (const char* env = std::getenv("SWOOP_DATA_DIR")) return env;
  return SWOOP_TEST_DATA_DIR;
}

inline bool have_data() { return std::filesystem::is_directory(data_dir()); }

// A fresh, empty folder for one test's files.
inline std::filesystem::path temp_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("swoop_test_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// Uniform points in a box, with a sprinkling of far-off outliers.
inline PointCloud random_cloud(std::size_t n, std::uint32_t seed, double size_m = 0.3) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> inside(-size_m / 2, size_m / 2);
  std::uniform_real_distribution<double> far(-3.0, 3.0);
  PointCloud cloud;
  for (std::size_t i = 0; i < n; ++i) {
    const bool outlier = i % 50 == 0;
    cloud.points_m.emplace_back(outlier ? far(rng) : inside(rng), outlier ? far(rng) : inside(rng),
                                1.0 + (outlier ? far(rng) : inside(rng)));
  }
  return cloud;
}

// A string's bytes, as decoders take them.
inline std::span<const std::uint8_t> bytes_of(const std::string& s) {
  return {reinterpret_cast<const std::uint8_t*>(s.data()), s.size()};
}

// The code of the swoop::Error that `f` throws (a test failure if it throws none);
// the message goes to `message` when given.
inline ErrorCode error_code_of(const std::function<void()>& f, std::string* message = nullptr) {
  try {
    f();
  } catch (const Error& e) {
    if (message) *message = e.what();
    return e.code();
  }
  ADD_FAILURE() << "no swoop::Error thrown";
  return ErrorCode::invalid_argument;
}

}  // namespace swoop::test

#define SWOOP_SKIP_WITHOUT_DATA()                                                                        \
  do {                                                                                                   \
    if (!swoop::test::have_data()) GTEST_SKIP() << "real data not found at " << swoop::test::data_dir(); \
  } while (0)
