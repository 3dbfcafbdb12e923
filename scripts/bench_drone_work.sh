#!/usr/bin/env bash
# Instructions of one 640 x 480 frame's work on the drone's computer, on x86-64 (callgrind, BUILD_DIR) and on
# aarch64 (build-aarch64 under QEMU with tests/cross/qemu_insn_count.c): counts, not times, from the same inputs
# (the first real D455 frame, else the synthetic scene), for
#   camera     encode_frame: JPEG q95 + RVL+zstd in the native message, as the publisher sends it (the send's
#              system calls not counted);
#   geometric  the vision server fully onboard: the geometric segmenter, the target, its grasp plan;
#   yolox      the same with YOLOX-Nano on ONNX Runtime (one thread; x86-64 as this machine's CPU dispatch lets
#              valgrind run it, aarch64 NEON) and depth masks.
# Per frame = (count of 1 + N frames - count of 1) / N: the set-up (a session, a first run) counted out; N is
# FRAMES, NETWORK_FRAMES for yolox (a minute a frame under callgrind). Then an estimate on paper of each on a Jetson
# Nano's Cortex-A57.
#   bash scripts/bench_drone_work.sh [BUILD_DIR] [AARCH64_BUILD_DIR] [FRAMES] [NETWORK_FRAMES]
set -euo pipefail
build=${1:-build}
cross=${2:-build-aarch64}
frames=${3:-10}
network_frames=${4:-2}
work=tests/swoop-test-drone-work
plugin=$build/tests/libswoop-qemu-insn-count.so
onnxruntime_arm64=/opt/swoop/onnxruntime-1.30.0-arm64/lib/libonnxruntime.so.1
for f in "$build/$work" "$cross/$work" "$plugin" "$onnxruntime_arm64"; do
  [ -e "$f" ] || { echo "missing $f: bash scripts/build.sh, then bash scripts/cross_build.sh aarch64" >&2; exit 2; }
done
command -v valgrind >/dev/null && command -v qemu-aarch64 >/dev/null || { echo "needs valgrind and qemu-user" >&2; exit 2; }

x86() { valgrind --tool=callgrind --callgrind-out-file=/dev/null "$build/$work" "$1" "$2" 2>&1 | sed -n 's/.*Collected : \([0-9]*\).*/\1/p'; }
arm() {
  SWOOP_ONNXRUNTIME_LIBRARY=$onnxruntime_arm64 qemu-aarch64 -plugin "$plugin" \
    "$cross/$work" "$1" "$2" 2>&1 | sed -n 's/^guest instructions: \([0-9]*\)/\1/p'
}
per_frame() { echo "($2 - $1) / $3" | bc; }

echo "| work | x86-64 instructions a frame | aarch64 instructions a frame | ratio | Jetson Nano estimate |"
echo "|---|---|---|---|---|"
for w in camera geometric yolox; do
  n=$frames
  [ "$w" = yolox ] && n=$network_frames
  "$build/$work" "$w" 1 >&2
  x=$(per_frame "$(x86 "$w" 1)" "$(x86 "$w" $((n + 1)))" "$n")
  a=$(per_frame "$(arm "$w" 1)" "$(arm "$w" $((n + 1)))" "$n")
  # Jetson Nano: four Cortex-A57 at 1.43 GHz; the work runs on one. Instructions a cycle assumed 1.0 to 1.5 (the
  # A57 decodes three a cycle; integer and NEON code of this kind retires about one to one and a half).
  printf "| %s | %'d | %'d | %.2f | %.1f-%.1f ms |\n" "$w" "$x" "$a" "$(echo "$a / $x" | bc -l)" \
    "$(echo "$a / (1.5 * 1430000)" | bc -l)" "$(echo "$a / (1.0 * 1430000)" | bc -l)"
done
echo "(the paper: 100 ms to get, compress and send a pair on the Jetson Nano)"
