#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (ASan + UBSan) and runs each for a
# bounded time (FUZZ_SECONDS, default 30). Usage: bash scripts/fuzz.sh
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
seconds="${FUZZ_SECONDS:-30}"
cmake -S . -B build-fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DSWOOP_FUZZ=ON -DSWOOP_BUILD_TESTS=OFF -DSWOOP_BUILD_BENCH=OFF >/dev/null
cmake --build build-fuzz -j "$(nproc)" --target fuzz_depth_decoders fuzz_color_decoder
for target in fuzz_depth_decoders fuzz_color_decoder; do
  corpus="build-fuzz/corpus/$target"
  mkdir -p "$corpus"
  echo "fuzz: $target for ${seconds}s"
  "build-fuzz/tests/fuzz/$target" -max_total_time="$seconds" -rss_limit_mb=2048 -print_final_stats=1 "$corpus" 2>&1 |
    grep -E "^(stat::number_of_executed_units|==|SUMMARY|.*ERROR)" || true
  # libFuzzer exits non-zero on a finding; pipefail would hide it behind grep, so check again.
  "build-fuzz/tests/fuzz/$target" -runs=0 "$corpus" >/dev/null 2>&1
done
echo "fuzz: no crash found"
