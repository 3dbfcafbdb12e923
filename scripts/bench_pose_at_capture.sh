#!/usr/bin/env bash
# Capture-to-reply latency of the whole system over loopback (synthetic camera at 15 fps, bridge at 31 Hz),
# once with --pose-at-capture interpolate (wait for the bridge's next pose) and once with extrapolate (plan at
# once), in one run; prints each mode's latency summary and the ratio of the medians. The bridge runs at 31 Hz,
# not 30, so that its requests drift through every phase of the camera's frames once a second: at exactly
# twice the frame rate one run would measure one arbitrary phase. Needs a build (scripts/build.sh).
# SWOOP_BENCH_SECONDS sets the time per mode (default 10).
set -euo pipefail
cd "$(dirname "$0")/.."
swoop=./build/src/swoop
seconds=${SWOOP_BENCH_SECONDS:-10}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
source scripts/bench_system.sh

run_mode() {
  local mode=$1
  run_system "$mode" synthetic --pose-at-capture "$mode"
  echo "== --pose-at-capture $mode"
  sed -n '/latency over/,/total/p' "$out/vision_$mode.log"
}

run_mode interpolate
run_mode extrapolate
awk -v a="$(median_of interpolate)" -v b="$(median_of extrapolate)" \
  'BEGIN {printf "capture to reply, median: interpolate %.1f ms, extrapolate %.1f ms: %.2fx\n", a, b, a / b}'
