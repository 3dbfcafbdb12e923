#!/usr/bin/env bash
# The main job on a fresh Debian 12 machine: install, build, and plan a grasp on
# the built-in synthetic D455 frame. Extra arguments go to `swoop demo`.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh
./build/src/swoop demo "$@"
