#!/usr/bin/env bash
# Interleaved A/B timing of bench_engine binaries on a noisy machine: runs every binary in turn,
# REPS rounds, and prints per benchmark the median (and min) of each binary and the ratio
# first/last. CPU time by default (robust to being descheduled); COL=wall for real time.
#   bench/ab.sh FILTER REPS THREADS /tmp/bench_old build/bench/bench_engine
set -euo pipefail
filter=$1 reps=$2 threads=$3
shift 3
out=$(mktemp)
for ((r = 0; r < reps; r++)); do
  for b in "$@"; do
    OMP_NUM_THREADS=$threads "$b" --benchmark_filter="$filter" --benchmark_min_time=0.2 2>/dev/null | grep '^BM_' |
      awk -v b="$(basename "$b")" -v col="${COL:-cpu}" '{print b, $1, (col == "wall" ? $2 : $4)}' >>"$out"
  done
done
python3 - "$out" <<'PY'
import collections, statistics, sys
times, names, bins = collections.defaultdict(list), [], []
for line in open(sys.argv[1]):
    b, n, t = line.split()
    times[(n, b)].append(float(t))
    if n not in names: names.append(n)
    if b not in bins: bins.append(b)
for n in names:
    med = [statistics.median(times[(n, b)]) for b in bins]
    cells = "  ".join(f"{b}: med {m:.4g} min {min(times[(n, b)]):.4g}" for b, m in zip(bins, med))
    print(f"{n:32s} {cells}  ratio(first/last) {med[0] / med[-1]:.3f}")
PY
rm -f "$out"
