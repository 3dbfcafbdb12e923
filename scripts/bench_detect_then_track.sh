#!/usr/bin/env bash
# Capture-to-reply latency of the whole system over loopback on a real frame (the 6-DoF GraspNet mustard
# bottle, streamed at 15 fps; bridge at 31 Hz, see bench_pose_at_capture.sh), with the real YOLOX-Nano naming
# the target "bottle": once with the detector inline (every frame waits for it) and once with detect-then-track
# (the detector on its own thread, frames labelled from its newest detection), in one run. Prints each mode's
# latency summary (with the detector's own time and the detection age) and the ratio of the medians and p95s.
# Needs a build (scripts/build.sh), ../shared/data and the model (../shared/models or $SWOOP_MODEL_DIR).
# SWOOP_BENCH_SECONDS sets the time per mode (default 10).
set -euo pipefail
cd "$(dirname "$0")/.."
swoop=./build/src/swoop
seconds=${SWOOP_BENCH_SECONDS:-10}
data=$(realpath -m "${SWOOP_DATA_DIR:-../shared/data}")/rgbd_6dof_graspnet
model=$(realpath -m "${SWOOP_MODEL_DIR:-../shared/models}")/yolox_nano/yolox_nano.onnx
for needed in "$data/mustard_color.png" "$model"; do
  [ -f "$needed" ] || { echo "bench_detect_then_track: skipped, $needed not found"; exit 0; }
done
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
source scripts/bench_system.sh
# The folder source wants NAME_color.png, NAME_depth.png and intrinsics.json: links to the data, not copies.
mkdir "$out/frames"
ln -s "$data/mustard_color.png" "$out/frames/mustard_color.png"
ln -s "$data/mustard_depth_mm.png" "$out/frames/mustard_depth.png"
ln -s "$data/intrinsics.json" "$out/frames/intrinsics.json"

run_mode() {
  local mode=$1
  shift
  run_system "$mode" "folder:$out/frames" --pose-at-capture extrapolate --segment yolox --yolox-model "$model" \
    --target-class bottle --reply-csv "$out/replies_$mode.csv" "$@"
  local labelled
  labelled=$(grep -c ',bottle,' "$out/replies_$mode.csv" || true)
  echo "== yolox $mode: $labelled replies named the bottle"
  sed -n '/latency over/,/det. age/p' "$out/vision_$mode.log"
}

run_mode inline
run_mode detect_then_track --detect-then-track
stat_of() { awk -v col="$2" '$1 == "total" {print $col}' "$out/vision_$1.log"; }
awk -v a="$(stat_of inline 2)" -v b="$(stat_of detect_then_track 2)" -v c="$(stat_of inline 3)" \
  -v d="$(stat_of detect_then_track 3)" \
  'BEGIN {printf "capture to reply: p50 inline %.1f ms, detect-then-track %.1f ms: %.2fx; p95 %.1f vs %.1f ms: %.2fx\n", a, b, a / b, c, d, c / d}'
