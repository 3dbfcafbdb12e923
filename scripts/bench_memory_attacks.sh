#!/usr/bin/env bash
# Peak memory of `swoop vision` under the memory attacks of issue 11, with its TCP gate and without one: the
# same server bound on an ipc endpoint (local peers pass no gate), which is how every TCP port took the
# attacks before the gate. Peak = VmHWM of the process after the attack, less its VmRSS before it.
# Last, under CURVE, a peer holding an admitted client's key: on ipc libzmq ends CURVE itself, as every port did
# before the gate ended it.
#   bash scripts/bench_memory_attacks.sh [BUILD_DIR]
set -euo pipefail
build=${1:-build}
swoop=$build/src/swoop
flood=$build/bench/swoop_zmtp_flood
[ -x "$swoop" ] && [ -x "$flood" ] || { echo "build $swoop and $flood first (ninja -C $build)"; exit 2; }
log=$(mktemp)
keys=$(mktemp -d)
trap 'rm -rf "$log" "$keys"' EXIT
vision_args=()

kib() { awk -v k="$1" '$1 == k":" {print $2}' "/proc/$2/status"; }

# attack ENDPOINT FLOOD-ARGS...: one fresh server, one attack.
attack() {
  local endpoint=$1; shift
  "$swoop" vision --endpoint "$endpoint" --bridge tcp://127.0.0.1:1 --summary-every 0 "${vision_args[@]}" >"$log" 2>&1 &
  local pid=$!
  sleep 2
  # a port "*" is resolved in the server's start line
  endpoint=$(sed -n 's/^vision: frames native on \([^ ,]*\).*/\1/p' "$log")
  local before; before=$(kib VmRSS "$pid")
  local said; said=$("$flood" "$1" "$endpoint" "${@:2}")
  sleep 0.5
  local peak; peak=$(kib VmHWM "$pid")
  local now; now=$(kib VmRSS "$pid")
  kill -TERM "$pid"; wait "$pid" || true
  local dropped; dropped=$(grep -c "dropped\|refused:" "$log" || true)
  local label="$*"
  [ "$1" = stolen ] && label="stolen $2 (CURVE, an admitted key)"
  printf "| %-38s | %-8s | %6.0f | %6.0f | %6.0f | %3s | %s |\n" "$label" "${endpoint%%:*}" \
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

mkdir -p "$keys/clients"
"$swoop" keys vision --dir "$keys" >/dev/null
"$swoop" keys camera --dir "$keys" >/dev/null
mv "$keys/camera.key" "$keys/clients/"
vision_args=(--curve-key "$keys/vision.key_secret" --curve-clients "$keys/clients")
for endpoint in "ipc://@swoop-attack-$$-$RANDOM" "tcp://127.0.0.1:*"; do
  attack "$endpoint" stolen 256 "$keys/camera.key_secret" "$keys/vision.key"
done
