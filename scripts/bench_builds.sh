#!/usr/bin/env bash
# Two builds of swoop side by side on the whole system (synthetic camera at 15 fps, the bridge at 31 Hz, see
# bench_system.sh): this build and another one (BASELINE=path/to/its/build/src/swoop), alone and with --record,
# taking turns run by run (ROUNDS times, default 2) so that both see the same machine. Prints each run's
# capture-to-reply median and, per setting, the medians' ratio (this build over the baseline). For refactors that
# must cost nothing. SWOOP_BENCH_SECONDS sets the time per run (default 8).
set -euo pipefail
cd "$(dirname "$0")/.."
baseline=${BASELINE:?set BASELINE to the swoop of the other build}
seconds=${SWOOP_BENCH_SECONDS:-8}
rounds=${ROUNDS:-2}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
source scripts/bench_system.sh

declare -A medians
for round in $(seq "$rounds"); do
  for build in this baseline; do
    swoop=./build/src/swoop
    [ "$build" = baseline ] && swoop=$baseline
    for setting in alone recording; do
      name="${build}_${setting}_$round"
      if [ "$setting" = recording ]; then
        run_system "$name" synthetic --record "$out/$name.mcap"
      else
        run_system "$name" synthetic
      fi
      m=$(median_of "$name")
      echo "round $round, $build build, $setting: capture to reply median $m ms"
      medians["${build}_$setting"]+="$m "
    done
  done
done
mean='{ for (i = 1; i <= NF; i++) s += $i; printf "%.1f", s / NF }'
for setting in alone recording; do
  a=$(echo "${medians[this_$setting]}" | awk "$mean")
  b=$(echo "${medians[baseline_$setting]}" | awk "$mean")
  ratio=$(awk -v a="$a" -v b="$b" 'BEGIN {printf "%.2f", a / b}')
  echo "$setting: this build $a ms, baseline $b ms (means of the medians of the rounds): ${ratio}x"
done
