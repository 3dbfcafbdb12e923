#!/usr/bin/env bash
# Every test on a fresh Debian 12 machine: install, build, run the unit and
# end-to-end tests. Tests on ../shared/data report themselves skipped when it is absent.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh
data_dir="$(realpath -m "${SWOOP_DATA_DIR:-../shared/data}")"
[ -d "$data_dir" ] || echo "swoop tests: real data not found at $data_dir; the tests on it report themselves skipped"
cd build
ctest --output-on-failure -j "$(nproc)"
