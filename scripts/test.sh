#!/usr/bin/env bash
# Every test on a fresh Debian 12 machine: install, build, run the unit and
# end-to-end tests. Tests on ../shared/data report themselves skipped when it is absent.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh
cd build
ctest --output-on-failure -j "$(nproc)"
