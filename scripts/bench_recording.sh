#!/usr/bin/env bash
# What `swoop vision --record FILE.mcap` costs the replies: the whole system over loopback (synthetic camera at
# 15 fps, bridge at 31 Hz, see bench_pose_at_capture.sh), run twice in turn, without and with the recording;
# prints each run's latency summary, the ratio of the capture-to-reply medians and what the recording holds.
# Needs a build (scripts/build.sh). SWOOP_BENCH_SECONDS sets the time per run (default 10).
set -euo pipefail
cd "$(dirname "$0")/.."
swoop=./build/src/swoop
seconds=${SWOOP_BENCH_SECONDS:-10}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT

run() {
  local name=$1
  shift
  "$swoop" bridge --bind tcp://127.0.0.1:2233 --pose-values 0 0 0.85 0 0 0 --rate 31 --quiet \
    --csv "$out/bridge_$name.csv" >/dev/null &
  local bridge=$!
  "$swoop" vision --endpoint tcp://127.0.0.1:5566 --bridge tcp://127.0.0.1:2233 --duration "$seconds" \
    --summary-every 0 "$@" >"$out/vision_$name.log" 2>&1 &
  local vision=$!
  "$swoop" camera --source synthetic --endpoint tcp://127.0.0.1:5566 --fps 15 >/dev/null 2>&1 &
  local camera=$!
  wait $vision
  wait $bridge
  kill -INT $camera
  wait $camera 2>/dev/null || true
  echo "== $name"
  sed -n '/latency over/,/total/p' "$out/vision_$name.log"
  grep "recorded" "$out/vision_$name.log" || true
}

run without
run recording --record "$out/run.mcap"
echo "recording: $(du -h "$out/run.mcap" | cut -f1) for ${seconds} s"
median_of() { awk '$1 == "total" {print $2}' "$out/vision_$1.log"; }
awk -v a="$(median_of recording)" -v b="$(median_of without)" \
  'BEGIN {printf "capture to reply, median: with the recording %.1f ms, without %.1f ms: %.2fx\n", a, b, a / b}'
