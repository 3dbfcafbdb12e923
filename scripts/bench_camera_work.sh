#!/usr/bin/env bash
# Instructions of the camera side's work on one 640 x 480 frame (encode_frame: JPEG q95 + RVL+zstd in the native
# message, as the publisher sends it; the send's system calls are not counted), on x86-64 (callgrind, BUILD_DIR)
# and on aarch64 (build-aarch64 under QEMU with tests/cross/qemu_insn_count.c): counts, not times, from the same
# inputs (the first real D455 frame, else the synthetic scene). Per frame = (count of N frames - count of 0) / N.
# Then an estimate on paper of that work on a Jetson Nano's Cortex-A57.
#   bash scripts/bench_camera_work.sh [BUILD_DIR] [AARCH64_BUILD_DIR] [FRAMES]
set -euo pipefail
build=${1:-build}
cross=${2:-build-aarch64}
frames=${3:-20}
work=tests/swoop-test-camera-work
plugin=$build/tests/libswoop-qemu-insn-count.so
for f in "$build/$work" "$cross/$work" "$plugin"; do
  [ -e "$f" ] || { echo "missing $f: bash scripts/build.sh, then bash scripts/cross_build.sh aarch64" >&2; exit 2; }
done
command -v valgrind >/dev/null && command -v qemu-aarch64 >/dev/null || { echo "needs valgrind and qemu-user" >&2; exit 2; }

x86() { valgrind --tool=callgrind --callgrind-out-file=/dev/null "$build/$work" "$1" 2>&1 | sed -n 's/.*Collected : \([0-9]*\).*/\1/p'; }
arm() { qemu-aarch64 -plugin "$plugin" "$cross/$work" "$1" 2>&1 | sed -n 's/^guest instructions: \([0-9]*\)/\1/p'; }
per_frame() { echo "($2 - $1) / $frames" | bc; }

"$build/$work" 1
x86_frame=$(per_frame "$(x86 0)" "$(x86 "$frames")")
arm_frame=$(per_frame "$(arm 0)" "$(arm "$frames")")
echo "| build | instructions a frame | ratio |"
echo "|---|---|---|"
printf "| x86-64 (callgrind, CPU dispatch as this machine) | %'d | 1.00 |\n" "$x86_frame"
printf "| aarch64 (QEMU plugin) | %'d | %.2f |\n" "$arm_frame" "$(echo "$arm_frame / $x86_frame" | bc -l)"
# Jetson Nano: four Cortex-A57 at 1.43 GHz; the work runs on one. Instructions a cycle assumed 1.0 to 1.5 (the
# A57 decodes three a cycle; integer and NEON code of this kind retires about one to one and a half).
for ipc in 1.0 1.5; do
  printf "Jetson Nano estimate at %s instructions a cycle: %.1f ms a frame (the paper: 100 ms to get, compress and send a pair)\n" \
    "$ipc" "$(echo "$arm_frame / ($ipc * 1430000)" | bc -l)"
done
