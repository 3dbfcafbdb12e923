#!/usr/bin/env bash
# CPU of `swoop vision` (CURVE on) under a flood of CURVE HELLOs with random keys, with its TCP gate (which limits
# each source's new connections) and without one: the same server bound on an ipc endpoint (local peers pass no
# gate), which is how its TCP port took the flood before the limit. CPU = the server's user + system time over
# the flood.
#   bash scripts/bench_handshake_flood.sh [BUILD_DIR] [SECONDS] [THREADS]
set -euo pipefail
build=${1:-build}
seconds=${2:-10}
threads=${3:-3}
swoop=$build/src/swoop
flood=$build/bench/swoop_zmtp_flood
[ -x "$swoop" ] && [ -x "$flood" ] || { echo "build $swoop and $flood first (ninja -C $build)"; exit 2; }
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
"$swoop" keys vision --dir "$dir" >/dev/null
"$swoop" keys camera --dir "$dir" >/dev/null
mkdir "$dir/clients" && cp "$dir/camera.key" "$dir/clients/"
ticks() { awk '{print $14 + $15}' "/proc/$1/stat"; }
hz=$(getconf CLK_TCK)

# attack ENDPOINT: one fresh server, one flood.
attack() {
  "$swoop" vision --endpoint "$1" --bridge tcp://127.0.0.1:1 --summary-every 0 \
    --curve-key "$dir/vision.key_secret" --curve-clients "$dir/clients" >"$dir/log" 2>&1 &
  local pid=$!
  sleep 2
  local endpoint; endpoint=$(sed -n 's/^vision: frames native on \([^ ,]*\).*/\1/p' "$dir/log")
  local before; before=$(ticks "$pid")
  local said; said=$("$flood" hello "$endpoint" "$seconds" "$threads")
  local after; after=$(ticks "$pid")
  kill -TERM "$pid"; wait "$pid" || true
  local lines; lines=$(grep -c "refused at accept\|dropped:" "$dir/log" || true)
  printf "| %-8s | %5.1f | %3s | %s |\n" "${endpoint%%:*}" "$(echo "($after - $before) / $hz" | bc -l)" "$lines" "$said"
}

echo "| link | server CPU s in ${seconds} s | lines said | the attacker saw |"
echo "|---|---|---|---|"
attack "ipc://@swoop-hello-$$-$RANDOM"
attack "tcp://127.0.0.1:*"
