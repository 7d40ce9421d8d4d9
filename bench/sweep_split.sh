#!/usr/bin/env bash
# Which split of 2 cores runs a sweep faster: 2 points at a time with 1 thread each (2 x 1) or 1
# point at a time with 2 threads (1 x 2)? The same 2-point sweep (scenes/quick.toml, N = 1688, rates
# 2 and 5, STRAIN strain units) both ways, interleaved REPEATS times; prints one benchmark line per
# run (conventions.md) and the median wall time of each split.
#   bench/sweep_split.sh [REPEATS]        env: BUILD (build), STRAIN (0.3)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${BUILD:-$root/build}
repeats=${1:-3}
strain=${STRAIN:-0.3}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for split in "2 1" "1 2"; do
  read -r jobs threads <<< "$split"
  cat > "$work/split-$jobs-$threads.toml" <<TOML
scene = "$root/scenes/quick.toml"
output = "points-$jobs-$threads"
jobs = $jobs
threads = $threads
[set]
run.strain = $strain
run.strain_min = 0
[grid]
flow.rate = [2, 5]
TOML
done
declare -A walls
for ((r = 0; r < repeats; ++r)); do
  for split in "2 1" "1 2"; do
    read -r jobs threads <<< "$split"
    rm -rf "$work/points-$jobs-$threads"
    t0=$(date +%s.%N)
    OMP_WAIT_POLICY=passive "$build/thicken" sweep "$work/split-$jobs-$threads.toml" --quiet
    t1=$(date +%s.%N)
    wall=$(awk -v a="$t0" -v b="$t1" 'BEGIN {printf "%.3f", b - a}')
    steps=$(/usr/bin/python3 -c "import h5py,glob; print(sum(int(h5py.File(f)['summary'].attrs['steps']) for f in glob.glob('$work/points-$jobs-$threads/rate-*.h5')))")
    printf 'thicken N=1688 threads=%s steps=%s wall_s=%.3f particle_steps_per_s=%.4g split=%sx%s\n' \
      "$threads" "$steps" "$wall" "$(awk -v s="$steps" -v w="$wall" 'BEGIN {print s * 1688 / w}')" "$jobs" "$threads"
    walls[$jobs-$threads]+="$wall "
  done
done
for key in 2-1 1-2; do
  printf 'split %s: median wall %s s\n' "${key/-/ x }" \
    "$(printf '%s\n' ${walls[$key]} | sort -g | awk '{a[NR]=$1} END {print (NR % 2) ? a[(NR+1)/2] : (a[NR/2] + a[NR/2+1]) / 2}')"
done
