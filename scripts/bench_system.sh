# Sourced by the whole-system benchmarks (bench_pose_at_capture.sh, bench_detect_then_track.sh,
# bench_observers.sh): one run over loopback of the bridge at 31 Hz (see bench_pose_at_capture.sh), the vision
# server for $seconds and a camera at 15 fps. Expects $swoop, $seconds and $out.
# run_system NAME SOURCE [VISION_ARGS...]: vision's output goes to $out/vision_NAME.log, the bridge's exchanges
# to $out/bridge_NAME.csv; `during_run NAME`, when the script defines it, is called once the three have started.
run_system() {
  local name=$1 source=$2
  shift 2
  "$swoop" bridge --bind tcp://127.0.0.1:2233 --pose-values 0 0 0.85 0 0 0 --rate 31 --quiet \
    --csv "$out/bridge_$name.csv" >/dev/null &
  local bridge=$!
  "$swoop" vision --endpoint tcp://127.0.0.1:5566 --bridge tcp://127.0.0.1:2233 --duration "$seconds" \
    --summary-every 0 "$@" >"$out/vision_$name.log" 2>&1 &
  local vision=$!
  "$swoop" camera --source "$source" --endpoint tcp://127.0.0.1:5566 --fps 15 >/dev/null 2>&1 &
  local camera=$!
  if declare -F during_run >/dev/null; then during_run "$name"; fi
  wait $vision
  wait $bridge
  kill -INT $camera
  wait $camera 2>/dev/null || true
}

# The median of the capture-to-reply latency in a run's summary, ms.
median_of() { awk '$1 == "total" {print $2}' "$out/vision_$1.log"; }
