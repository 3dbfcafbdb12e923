#!/usr/bin/env bash
# Configures and builds swoop into build/ (Release, warnings as errors).
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DSWOOP_WERROR=ON -DSWOOP_BUILD_TESTS=ON >/dev/null
cmake --build build -j "$(nproc)"
