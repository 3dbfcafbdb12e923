#!/usr/bin/env bash
# The main job on a fresh Debian 12 machine: install, build, plan a grasp on the
# built-in synthetic D455 frame, then run the whole system on it over loopback:
# swoop camera -> swoop vision -> swoop bridge, with per-reply targets and the
# vision server's latency summary. SWOOP_DEMO_SECONDS sets how long (default 5).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh swoop
swoop=./build/src/swoop
out=swoop_demo_output
seconds=${SWOOP_DEMO_SECONDS:-5}

echo "== one frame: swoop demo"
"$swoop" demo --out-dir "$out" --no-json

echo
echo "== keys: the vision server's pair, and the camera's and the bridge's, which it admits (CurveZMQ)"
keys="$out/keys"
for name in vision camera bridge; do "$swoop" keys "$name" --dir "$keys" --force; done
mkdir -p "$keys/clients"
cp "$keys/camera.key" "$keys/bridge.key" "$keys/clients/"

echo
echo "== the system: camera -> vision -> bridge over loopback for ${seconds} s, every link CURVE"
# The bridge holds the scene's drone pose (hovering 0.85 m above the origin, level) and stops when the
# vision server says "closing"; the vision server stops after the run and says it.
"$swoop" bridge --bind tcp://127.0.0.1:2222 --pose-values 0 0 0.85 0 0 0 --rate 30 --print-every 6 \
  --csv "$out/bridge.csv" --curve-key "$keys/bridge.key_secret" --curve-server "$keys/vision.key" &
bridge=$!
"$swoop" vision --endpoint tcp://127.0.0.1:5555 --bridge tcp://127.0.0.1:2222 --duration "$seconds" \
  --summary-every 0 --reply-csv "$out/replies.csv" --latency-csv "$out/latency.csv" \
  --curve-key "$keys/vision.key_secret" --curve-clients "$keys/clients" &
vision=$!
"$swoop" camera --source synthetic --endpoint tcp://127.0.0.1:5555 --fps 15 \
  --curve-key "$keys/camera.key_secret" --curve-server "$keys/vision.key" &
camera=$!
trap 'kill $camera $vision $bridge 2>/dev/null || true' EXIT
wait $vision
wait $bridge
kill -INT $camera
wait $camera
trap - EXIT
echo "== wrote $out/{bridge,replies,latency}.csv"
