#!/usr/bin/env bash
# Configures and builds swoop into build/ (Release, warnings as errors). With target names, only those
# (scripts/demo.sh builds `swoop` alone); without, everything: tests, benchmarks, swoop-bench.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DSWOOP_WERROR=ON -DSWOOP_BUILD_TESTS=ON >/dev/null
if [ $# -gt 0 ]; then
  cmake --build build -j "$(nproc)" --target "$@"
else
  cmake --build build -j "$(nproc)"
fi
