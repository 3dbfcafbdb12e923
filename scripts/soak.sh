#!/usr/bin/env bash
# A bounded soak of the three real processes over loopback, with the faults of issue 11 one after the other
# while they run: the camera killed and restarted, the bridge stopped (SIGSTOP) past the heartbeat timeout and
# resumed, then killed and restarted, an endless message and twenty stalled connections on the frame port
# (build/bench/swoop_zmtp_flood). The vision server's RSS is sampled every second. Prints one row per phase
# (targets answered, the server's largest RSS) and fails when the server died, a phase after a fault got no
# target, or RSS passed the ceiling.
#   bash scripts/soak.sh [SECONDS_PER_PHASE (default 8)] [RSS_CEILING_MIB (default 400)]
set -euo pipefail
cd "$(dirname "$0")/.."
phase_s=${1:-8}
ceiling_mib=${2:-400}
swoop=./build/src/swoop
flood=./build/bench/swoop_zmtp_flood
[ -x "$swoop" ] && [ -x "$flood" ] || { echo "soak: build first (bash scripts/build.sh)"; exit 2; }
out=$(mktemp -d)
pids=()
trap 'kill "${pids[@]}" 2>/dev/null || true; rm -rf "$out"' EXIT
frame=tcp://127.0.0.1:5577
bridge_at=tcp://127.0.0.1:2277

start_bridge() {
  "$swoop" bridge --bind "$bridge_at" --rate 20 --timeout-ms 500 --quiet --csv "$out/bridge_$1.csv" >/dev/null 2>&1 &
  bridge=$!
  pids+=("$bridge")
}
start_camera() {
  "$swoop" camera --endpoint "$frame" --fps 15 --timeout-ms 300 >/dev/null 2>&1 &
  camera=$!
  pids+=("$camera")
}
targets() { cat "$out"/bridge_*.csv 2>/dev/null | grep -c ",target," || true; }
rss_mib() { awk '/VmRSS/ {print int($2 / 1024)}' "/proc/$vision/status"; }

"$swoop" vision --endpoint "$frame" --bridge "$bridge_at" --summary-every 0 >"$out/vision.log" 2>&1 &
vision=$!
pids+=("$vision")
start_bridge 1
start_camera
failed=0
generation=1
printf "| phase | targets | largest RSS MiB |\n|---|---|---|\n"
# phase NAME fg|bg ACTION...: runs ACTION (a restart in the foreground, an attack in the background while the
# phase is sampled); a phase must end with targets.
phase() {
  local name=$1 mode=$2 before largest=0
  shift 2
  before=$(targets)
  if [ "$mode" = fg ]; then "$@"; else "$@" & fi
  for _ in $(seq "$phase_s"); do
    sleep 1
    kill -0 "$vision" 2>/dev/null || { echo "soak: the vision server died in '$name'"; tail "$out/vision.log"; exit 1; }
    local now; now=$(rss_mib)
    [ "$now" -gt "$largest" ] && largest=$now
  done
  [ "$mode" = fg ] || wait $! 2>/dev/null || true
  local got=$(( $(targets) - before ))
  printf "| %s | %d | %d |\n" "$name" "$got" "$largest"
  [ "$got" -gt 0 ] || { echo "soak: no target in '$name'"; failed=1; }
  [ "$largest" -le "$ceiling_mib" ] || { echo "soak: RSS $largest MiB over $ceiling_mib"; failed=1; }
}
restart_camera() { kill -KILL "$camera"; wait "$camera" 2>/dev/null || true; sleep 1; start_camera; }
pause_bridge() { kill -STOP "$bridge"; sleep 4; kill -CONT "$bridge"; }
restart_bridge() {
  kill -KILL "$bridge"
  wait "$bridge" 2>/dev/null || true
  sleep 1
  generation=$((generation + 1))
  start_bridge "$generation"
}

phase "steady" fg true
phase "camera killed, restarted" fg restart_camera
phase "bridge stopped 4 s, resumed" fg pause_bridge
phase "bridge killed, restarted" fg restart_bridge
phase "endless message on the frame port" bg "$flood" flood "$frame" 1024
# The gate admits max_connections (4) at a time and closes the idlest for a newcomer: most of the 20 are closed
# at once, and swoop_zmtp_flood says how many it held stalled.
phase "20 connections that stall, tried on the frame port" bg "$flood" stall "$frame" 20 16
phase "after the faults" fg true
kill -TERM "$vision"
wait "$vision" || true
grep -E "links \(|frames \(" "$out/vision.log" | tail -2
exit "$failed"
