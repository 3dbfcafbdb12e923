#!/usr/bin/env bash
# What watching the vision server costs the replies to the bridge: the whole system over loopback (synthetic
# camera at 15 fps, bridge at 31 Hz, see bench_pose_at_capture.sh), run three times in turn: alone, with
# `--record FILE.mcap`, and with `--view` watched by two viewers subscribed to every channel (the official
# Foxglove client, decoding every message, on the same machine). Prints each run's latency summary and the
# ratios of the capture-to-reply medians. Needs a build (scripts/build.sh) and the npm test tools (tests/npm,
# installed by scripts/test.sh). SWOOP_BENCH_SECONDS sets the time per run (default 10).
set -euo pipefail
cd "$(dirname "$0")/.."
swoop=./build/src/swoop
seconds=${SWOOP_BENCH_SECONDS:-10}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT

source scripts/bench_system.sh

# Two viewers of the `viewed` run, each subscribed to every channel.
during_run() {
  [ "$1" = viewed ] || return 0
  sleep 1
  for viewer in 1 2; do
    (cd tests/npm && node foxglove_view.mjs ws://127.0.0.1:8799 1000000000 $((seconds - 2)) >"$out/viewer_$viewer.json" || true) &
  done
}

run() {
  local name=$1
  shift
  run_system "$name" synthetic "$@"
  echo "== $name"
  sed -n '/latency over/,/total/p' "$out/vision_$name.log"
  grep "recorded\|view:.*messages" "$out/vision_$name.log" || true
}

run without
run recording --record "$out/run.mcap"
echo "recording: $(du -h "$out/run.mcap" | cut -f1) for ${seconds} s"
run viewed --view 127.0.0.1:8799
wait
for viewer in 1 2; do
  node -e 'const v = JSON.parse(require("fs").readFileSync(process.argv[1]));
    const n = Object.values(v.topics).map((t) => t.messages.length);
    console.log(`viewer: ${n.reduce((a, b) => a + b, 0)} messages on ${n.filter((c) => c > 0).length} channels`);' \
    "$out/viewer_$viewer.json"
done
for observed in recording viewed; do
  awk -v a="$(median_of $observed)" -v b="$(median_of without)" -v what="$observed" \
    'BEGIN {printf "capture to reply, median: %s %.1f ms, alone %.1f ms: %.2fx\n", what, a, b, a / b}'
done
