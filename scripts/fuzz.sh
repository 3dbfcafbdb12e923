#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (ASan + UBSan) and runs each for a
# bounded time (FUZZ_SECONDS, default 30). Usage: bash scripts/fuzz.sh
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
seconds="${FUZZ_SECONDS:-30}"
cmake -S . -B build-fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DSWOOP_FUZZ=ON -DSWOOP_BUILD_TESTS=OFF -DSWOOP_BUILD_BENCH=OFF >/dev/null
cmake --build build-fuzz -j "$(nproc)" --target fuzz_depth_decoders fuzz_color_decoder fuzz_wire_messages
for target in fuzz_depth_decoders fuzz_color_decoder fuzz_wire_messages; do
  corpus="build-fuzz/corpus/$target"
  log="build-fuzz/$target.log"
  mkdir -p "$corpus"
  echo "fuzz: $target for ${seconds}s"
  if ! "build-fuzz/tests/fuzz/$target" -max_total_time="$seconds" -rss_limit_mb=2048 -print_final_stats=1 \
      -artifact_prefix=build-fuzz/ "$corpus" >"$log" 2>&1; then
    grep -E "ERROR|SUMMARY|==[0-9]+==" "$log" | head -40
    echo "fuzz: $target found a crash; the input is in build-fuzz/ (crash-* or leak-*)"
    exit 1
  fi
  grep -E "^stat::number_of_executed_units" "$log"
done
echo "fuzz: no crash found"
