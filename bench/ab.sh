#!/usr/bin/env bash
# Interleaved A/B timing of bench_engine binaries on a noisy machine: runs every binary in turn,
# REPS rounds, and prints per benchmark the median (and min) of each binary and the ratio
# first/last. CPU time by default (robust to being descheduled); COL=wall for real time.
# Each round runs a fresh copy of each binary: on these VMs the same executable runs up to 10 %
# faster or slower depending on where its file's pages sit in memory (a copy, or a drop of the
# page cache, moves them), so one file per binary would carry that offset into every round.
#   bench/ab.sh FILTER REPS THREADS /tmp/bench_old build/bench/bench_engine
set -euo pipefail
filter=$1 reps=$2 threads=$3
shift 3
out=$(mktemp)
copies=$(mktemp -d)
trap 'rm -rf "$out" "$copies"' EXIT
for ((r = 0; r < reps; r++)); do
  for b in "$@"; do
    copy=$copies/$(basename "$b")
    cp "$b" "$copy"
    OMP_NUM_THREADS=$threads "$copy" --benchmark_filter="$filter" --benchmark_min_time=0.2 2>/dev/null | grep '^BM_' |
      awk -v b="$(basename "$b")" -v col="${COL:-cpu}" '{print b, $1, (col == "wall" ? $2 : $4)}' >>"$out"
    rm -f "$copy"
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
