#!/usr/bin/env bash
# The drone side for the drone's computer (Jetson, Raspberry Pi class: aarch64), built on this x86-64 Debian 12:
# Debian's cross toolchain and arm64 -dev packages through multiarch, then swoop-camera, the libraries it links
# and their tests (SWOOP_DRONE_ONLY) into build-aarch64/, and those tests run as aarch64 binaries under
# qemu-user-static. The cross-architecture tests of the native build (tests/system/cross_arch_test.cpp) use it.
#   bash scripts/cross_build.sh aarch64 [--no-tests]
set -euo pipefail
cd "$(dirname "$0")/.."
[ "${1:-}" = aarch64 ] || { echo "usage: bash scripts/cross_build.sh aarch64 [--no-tests]" >&2; exit 2; }
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"

packages=(
  crossbuild-essential-arm64 qemu-user-static qemu-user
  libzmq3-dev:arm64 libsodium-dev:arm64 libzstd-dev:arm64 zlib1g-dev:arm64 libprotobuf-dev:arm64
  libjpeg62-turbo-dev:arm64 libpng-dev:arm64 libtiff-dev:arm64 libopencv-core-dev:arm64 libopencv-imgproc-dev:arm64
  libboost-dev:arm64 libgtest-dev:arm64
)
# arm64 beside amd64; the next install then updates the package lists for it.
dpkg --print-foreign-architectures | grep -qx arm64 || $SUDO dpkg --add-architecture arm64
bash scripts/install_packages.sh cross_build "${packages[@]}"

cmake -S . -B build-aarch64 -G Ninja -DCMAKE_TOOLCHAIN_FILE=cmake/toolchains/aarch64-linux-gnu.cmake \
  -DCMAKE_BUILD_TYPE=Release -DSWOOP_WERROR=ON -DSWOOP_DRONE_ONLY=ON >/dev/null
cmake --build build-aarch64 -j "$(nproc)"
aarch64-linux-gnu-readelf -h build-aarch64/src/swoop-camera | sed -n 's/^ *Machine: *\(.*\)/cross_build: swoop-camera for \1/p'
[ "${2:-}" = --no-tests ] && exit 0
# Under emulation: every test of the drone's libraries (ctest runs them through qemu-aarch64-static).
ctest --test-dir build-aarch64 --output-on-failure -j "$(nproc)"
