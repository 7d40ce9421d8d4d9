#!/usr/bin/env bash
# Cost per particle-step against system size (issue 4, goal 3) on the peer scene's physics (all terms,
# lubrication noise on), from fresh packings at phi 0.56, plus the peak memory per particle.
# Prints one conventions.md line per N (with peak_rss_MB and the cost relative to the first N), e.g.
#   bench/scale.sh                  N = 13500, 1e5, 1e6 at 2 threads
#   THREADS=1 SIZES="13500 100000" bench/scale.sh
# Env: THREADS (2), SIZES, BUILD (build), REPEAT (1; rounds over all sizes, use an odd count), WORK
# (particle-steps per run, 4e7). Steps and strain assume the peer scene's dt 5e-6 and rate 5.
# Packings are made once by `thicken pack` and cached in $PEER_CACHE (default: thicken-peer in /tmp).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${BUILD:-$root/build}
threads=${THREADS:-2}
sizes=${SIZES:-13500 100000 1000000}
repeat=${REPEAT:-1}
work=${WORK:-4e7}
cache=${PEER_CACHE:-${TMPDIR:-/tmp}/thicken-peer}
mkdir -p "$cache"
cache=$(cd "$cache" && pwd)  # absolute: system.init is resolved relative to the scene file
[[ -x $build/thicken ]] || { echo "build thicken first (make build)" >&2; exit 2; }
[[ -x /usr/bin/time ]] || { echo "bench/scale.sh needs GNU time (apt-get install time)" >&2; exit 2; }

median() { sort -g | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }

# Rounds outside, sizes inside: the sizes of one round run minutes apart at most, and cost_vs_first
# is the median over rounds of each round's own ratio, so the machine's drift (here up to 40 % within
# minutes) stays out of it as far as it can.
steps_of() { awk -v w="$work" -v n="$1" 'BEGIN{s = int(w / n); print (s < 20 ? 20 : s)}'; }
for n in $sizes; do
  data=$cache/scale-$n.data
  if [[ ! -s $data ]]; then  # written under a temporary name, so an interrupted pack is not reused
    "$build/thicken" pack --N "$n" --phi 0.56 --seed 7 -o "$data.tmp" >/dev/null && mv "$data.tmp" "$data"
  fi
done
results=$(mktemp -d)
trap 'rm -rf "$results"' EXIT
for ((r = 0; r < repeat; r++)); do
  for n in $sizes; do
    strain=$(awk -v s="$(steps_of "$n")" 'BEGIN{printf "%.10g", s * 5e-6 * 5}')
    log=$results/log
    /usr/bin/time -v "$build/thicken" run "$root/scenes/peer-1688.toml" --set system.init="\"$cache/scale-$n.data\"" \
      --set run.strain="$strain" --set run.strain_min=0 --set analysis.enabled=false \
      -o "$cache/scale-$n.h5" --threads "$threads" --quiet >"$log" 2>&1
    # rate, the engine's wall time (set-up excluded) and the peak resident kB of round r
    awk -v r="$r" '/throughput/ {x = $2} /wall time/ {w = $3} /Maximum resident/ {split($0, a, ":"); kb = a[2] + 0}
      END {print r, x, w, kb}' "$log" >>"$results/$n"
  done
done
first=${sizes%% *}
for n in $sizes; do
  rate=$(awk '{print $2}' "$results/$n" | median)
  wall=$(awk '{print $3}' "$results/$n" | median)
  kb=$(awk 'BEGIN{m = 0} $4 > m {m = $4} END {print m}' "$results/$n")
  cost=$(paste -d' ' "$results/$first" "$results/$n" | awk '{print $2 / $6}' | median)
  # bytes_per_particle is the whole process's peak (libraries and buffers included) over N
  awk -v n="$n" -v t="$threads" -v s="$(steps_of "$n")" -v w="$wall" -v x="$rate" -v kb="$kb" -v c="$cost" 'BEGIN{
    printf "thicken N=%d threads=%d steps=%d wall_s=%.3f particle_steps_per_s=%.4g peak_rss_MB=%.0f bytes_per_particle=%.0f cost_vs_first=%.3f\n",
      n, t, s, w, x, kb / 1024, kb * 1024 / n, c}'
done
