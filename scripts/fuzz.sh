#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (ASan + UBSan) and runs each for
# FUZZ_RUNS inputs (default 300000) from a fixed seed, so that a run is repeatable:
# the same binary explores the same inputs on every machine (FUZZ_SECONDS, default
# 120, only caps the time). FUZZ_SEED picks another sequence for longer hunts.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
runs="${FUZZ_RUNS:-300000}"
seconds="${FUZZ_SECONDS:-120}"
seed="${FUZZ_SEED:-1}"
cmake -S . -B build-fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DSWOOP_FUZZ=ON -DSWOOP_BUILD_TESTS=OFF -DSWOOP_BUILD_BENCH=OFF >/dev/null
cmake --build build-fuzz -j "$(nproc)" --target fuzz_depth_decoders fuzz_color_decoder fuzz_wire_messages fuzz_recordings fuzz_ros2_messages \
  fuzz_gate_codecs
for target in fuzz_depth_decoders fuzz_color_decoder fuzz_wire_messages fuzz_recordings fuzz_ros2_messages \
  fuzz_gate_codecs; do
  corpus="build-fuzz/corpus/$target"
  log="build-fuzz/$target.log"
  rm -rf "$corpus" && mkdir -p "$corpus"  # a fresh corpus: the run depends on the seed alone
  echo "fuzz: $target, $runs inputs from seed $seed"
  if ! "build-fuzz/tests/fuzz/$target" -seed="$seed" -runs="$runs" -max_total_time="$seconds" -rss_limit_mb=2048 \
      -print_final_stats=1 \
      -artifact_prefix=build-fuzz/ "$corpus" >"$log" 2>&1; then
    grep -E "ERROR|SUMMARY|==[0-9]+==" "$log" | head -40
    echo "fuzz: $target found a crash; the input is in build-fuzz/ (crash-* or leak-*)"
    exit 1
  fi
  grep -E "^stat::number_of_executed_units" "$log"
done
echo "fuzz: no crash found"
