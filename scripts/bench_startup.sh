#!/usr/bin/env bash
# What a user waits for before swoop does anything: whole processes, many runs, medians. `swoop --help`, `swoop
# plan --cloud` on a 195-point cloud of the recordings (or a made-up 300-point one without them), and the
# camera's start (`swoop camera --help`, and swoop-camera's, which has no baseline). With BASELINE (another build's swoop, e.g. one of the commit before),
# the same commands on it, in the same run, and the ratios.
# Usage: bash scripts/bench_startup.sh [BASELINE_SWOOP] [RUNS]
set -euo pipefail
cd "$(dirname "$0")/.."
swoop=./build/src/swoop
baseline=${1:-}
runs=${2:-30}
cloud="${SWOOP_DATA_DIR:-../shared/data}/d455_detectron_realsense/clouds/pointcloud_bottle_5.pcd"
if [ ! -f "$cloud" ]; then
  cloud=$(mktemp --suffix=.xyz)
  awk 'BEGIN { srand(1); for (i = 0; i < 300; i++) printf "%f %f %f\n", rand() * 0.06, rand() * 0.2, 0.6 + rand() * 0.06 }' >"$cloud"
fi

# Median wall time of a command in milliseconds.
median_ms() {
  local times=()
  for _ in $(seq "$runs"); do
    local start=${EPOCHREALTIME/./}  # microseconds, read without starting a process
    "$@" >/dev/null 2>&1
    times+=($((${EPOCHREALTIME/./} - start)))
  done
  printf '%s\n' "${times[@]}" | sort -n | awk '{ t[NR] = $1 } END { printf "%.1f", (NR % 2 ? t[(NR + 1) / 2] : (t[NR / 2] + t[NR / 2 + 1]) / 2) / 1000 }'
}

printf '%-34s %10s' "command ($runs runs, median ms)" "this build"
[ -n "$baseline" ] && printf ' %10s %8s' "baseline" "ratio"
printf '\n'
for label in "swoop --help" "swoop plan --cloud (195 points)" "swoop camera --help"; do
  case $label in
    *plan*) args=(plan --cloud "$cloud") ;;
    *camera*) args=(camera --help) ;;
    *) args=(--help) ;;
  esac
  ours=$(median_ms "$swoop" "${args[@]}")
  printf '%-34s %10s' "$label" "$ours"
  if [ -n "$baseline" ]; then
    theirs=$(median_ms "$baseline" "${args[@]}")
    printf ' %10s %7sx' "$theirs" "$(awk -v a="$theirs" -v b="$ours" 'BEGIN { printf "%.1f", a / b }')"
  fi
  printf '\n'
done
printf '%-34s %10s\n' "swoop-camera --help (the drone's)" "$(median_ms ./build/src/swoop-camera --help)"
printf 'shared libraries loaded: swoop %s, then the command'"'"'s swoop-full %s (swoop-camera %s, swoop-vision %s)' \
  "$(ldd "$swoop" | wc -l)" "$(ldd ./build/src/swoop-full | wc -l)" "$(ldd ./build/src/swoop-camera | wc -l)" \
  "$(ldd ./build/src/swoop-vision | wc -l)"
[ -n "$baseline" ] && printf ' (baseline %s)' "$(ldd "$baseline" | wc -l)"
printf '\n'
