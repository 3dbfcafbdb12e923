#!/usr/bin/env bash
# Installs every Debian 12 package swoop needs to build, test and benchmark, then ONNX Runtime's official
# binaries outside the source tree (scripts/install_onnxruntime.sh: Debian 12 has none).
# Idempotent: safe to run on a bare machine (as root) and again on a set-up one.
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(
  build-essential cmake ninja-build pkg-config git
  libeigen3-dev
  libopencv-dev libjpeg62-turbo-dev libpng-dev libtiff-dev
  libopen3d-dev
  nlohmann-json3-dev libcli11-dev libzstd-dev libzmq3-dev libsodium-dev libboost-dev libfastrtps-dev
  cyclonedds-dev cyclonedds-tools
  libprotobuf-dev protobuf-compiler libonnx-dev
  libgtest-dev libgmock-dev libbenchmark-dev faketime
  clang libclang-rt-14-dev
)

bash scripts/install_packages.sh setup "${packages[@]}"
bash scripts/install_onnxruntime.sh
