#!/usr/bin/env bash
# Every test on a fresh Debian 12 machine: install, build, run the unit and
# end-to-end tests. Tests on ../shared/data report themselves skipped when it is absent.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh
# Test-time tools from npm (tests/npm): the official libraries our formats are checked against. Never
# needed to run swoop. Debian's Node.js when the machine has none.
if ! command -v npm >/dev/null; then
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  $SUDO apt-get install -y -qq nodejs npm
fi
(cd tests/npm && npm ci --no-audit --no-fund --loglevel=error)
# Debian's Chromium, driven headless by playwright-core: the live view's page (test time only).
if ! command -v chromium >/dev/null; then
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends chromium >/dev/null
fi
# What runs on the drone (the camera and the vision server) built for aarch64 and its tests run under qemu (about
# 11 minutes); the tests below then compare the two builds and run the aarch64 processes with this build's.
bash scripts/cross_build.sh aarch64
data_dir="$(realpath -m "${SWOOP_DATA_DIR:-../shared/data}")"
[ -d "$data_dir" ] || echo "swoop tests: real data not found at $data_dir; the tests on it report themselves skipped"
cd build
ctest --output-on-failure -j "$(nproc)"
