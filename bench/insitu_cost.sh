#!/usr/bin/env bash
# Cost of the in-situ analysis: the default scene with analysis on and off, same strain, medians of
# REPEAT runs; prints both in the conventions.md line format and the overhead in percent.
#   bench/insitu_cost.sh [strain]   (default strain 1; BUILD, REPEAT as in peer.sh)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${BUILD:-$root/build}
strain=${1:-1}
repeat=${REPEAT:-3}
out=${TMPDIR:-/tmp}/thicken-insitu.h5
median() { sort -g | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }
run() {  # analysis on|off -> median wall seconds of the step loop
  local walls=()
  for ((r = 0; r < repeat; r++)); do
    walls+=("$("$build/thicken" run "$root/scenes/quick.toml" --set run.strain="$strain" \
      --set analysis.enabled="$1" -o "$out" --quiet | awk '/wall time/ {print $3}')")
  done
  printf '%s\n' "${walls[@]}" | median
}
on=$(run true)
off=$(run false)
steps=$(awk -v s="$strain" 'BEGIN{print int(s / (5 * 5.877e-6) + 0.5)}')
for pair in "analysis $on" "no-analysis $off"; do
  set -- $pair
  awk -v w="$2" -v s="$steps" -v tag="$1" \
    'BEGIN{printf "thicken N=1688 threads=2 steps=%d wall_s=%.3f particle_steps_per_s=%.4g (%s)\n", s, w, 1688*s/w, tag}'
done
awk -v a="$on" -v b="$off" 'BEGIN{printf "in-situ analysis overhead: %.2f %% of the run wall time\n", 100*(a-b)/b}'
