#!/usr/bin/env bash
# Peak memory of `swoop vision` under the memory attacks of issue 11, with its TCP gate and without one: the
# same server bound on an ipc endpoint (local peers pass no gate), which is how every TCP port took the
# attacks before the gate. Peak = VmHWM of the process after the attack, less its VmRSS before it.
#   bash scripts/bench_memory_attacks.sh [BUILD_DIR]
set -euo pipefail
build=${1:-build}
swoop=$build/src/swoop
flood=$build/bench/swoop_zmtp_flood
[ -x "$swoop" ] && [ -x "$flood" ] || { echo "build $swoop and $flood first (ninja -C $build)"; exit 2; }
log=$(mktemp)
trap 'rm -f "$log"' EXIT

kib() { awk -v k="$1" '$1 == k":" {print $2}' "/proc/$2/status"; }

# attack ENDPOINT FLOOD-ARGS...: one fresh server, one attack.
attack() {
  local endpoint=$1; shift
  "$swoop" vision --endpoint "$endpoint" --bridge tcp://127.0.0.1:1 --summary-every 0 >"$log" 2>&1 &
  local pid=$!
  sleep 2
  # a port "*" is resolved in the server's start line
  endpoint=$(sed -n 's/^vision: frames native on \([^,]*\),.*/\1/p' "$log")
  local before; before=$(kib VmRSS "$pid")
  local said; said=$("$flood" "$1" "$endpoint" "${@:2}")
  sleep 0.5
  local peak; peak=$(kib VmHWM "$pid")
  local now; now=$(kib VmRSS "$pid")
  kill -TERM "$pid"; wait "$pid" || true
  local dropped; dropped=$(grep -c "dropped\|refused:" "$log" || true)
  printf "| %-38s | %-8s | %6.0f | %6.0f | %6.0f | %3s | %s |\n" "$*" "${endpoint%%:*}" \
    "$(echo "$before / 1024" | bc -l)" "$(echo "($peak - $before) / 1024" | bc -l)" \
    "$(echo "($now - $before) / 1024" | bc -l)" "$dropped" "$said"
}

echo "| attack | link | RSS before MiB | peak growth MiB | left after MiB | drops logged | the attacker saw |"
echo "|---|---|---|---|---|---|---|"
for args in "flood 1024" "stall 20 60" "stall 20 16"; do
  # shellcheck disable=SC2086
  attack "ipc://@swoop-attack-$$-$RANDOM" $args
  # shellcheck disable=SC2086
  attack "tcp://127.0.0.1:*" $args
done
