cmake_minimum_required(VERSION 3.25)
project(swoop VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(SWOOP_WERROR "Treat compiler warnings as errors" OFF)
option(SWOOP_BUILD_TESTS "Build the unit and end-to-end tests" ON)
option(SWOOP_BUILD_BENCH "Build the benchmarks" ON)
option(SWOOP_FUZZ "Build the libFuzzer targets (needs clang++)" OFF)
# The drone's build (scripts/cross_build.sh): swoop-camera and swoop-vision, the libraries they link and the tests
# chosen to run under emulation; no Open3D, evaluation or benchmarks.
option(SWOOP_DRONE_BUILD "Build what runs on the drone's computer (scripts/cross_build.sh)" OFF)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
if(SWOOP_DRONE_BUILD)
  include(cmake/opencv_without_config.cmake)
else()
  find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs dnn)
  find_package(Open3D REQUIRED)  # 0.16.1 in Debian 12; its config rejects version requests
  find_package(OpenMP REQUIRED)
endif()

include(cmake/warnings.cmake)
include(cmake/layers.cmake)
include(cmake/onnxruntime.cmake)

# Real data lives beside the repository; tests and benchmarks read it from there.
set(SWOOP_DATA_DIR "${CMAKE_SOURCE_DIR}/../shared/data" CACHE PATH "Directory of the real RGB-D recordings")
# Where model weights are looked for when no path is given ($SWOOP_MODEL_DIR overrides it at run time).
set(SWOOP_MODEL_DIR "${CMAKE_SOURCE_DIR}/../shared/models" CACHE PATH "Directory of the model weights")

# The same floating point on every architecture: aarch64 would fuse multiply-adds (one rounding) where x86-64,
# whose AVX2 clones have no FMA, rounds twice, and the cloud stage would part by the last bit
# (tests/system/cross_arch_test.cpp compares the two builds).
add_compile_options(-ffp-contract=off)

if(SWOOP_FUZZ)
  # The fuzzed libraries carry the sanitizers too, so that a bug inside them is reported.
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
endif()
add_subdirectory(src)
swoop_check_layers()
if(SWOOP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SWOOP_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(SWOOP_BUILD_BENCH AND NOT SWOOP_DRONE_BUILD)
  add_subdirectory(bench)
endif()
