#!/usr/bin/env bash
# Issue 4, goal 2: thicken at 2 threads against 1 thread on the peer scene (the packing, all its
# terms, as bench/peer.sh runs it), and whether the two give the same bits.
# The 1- and 2-thread runs alternate within each round (which goes first alternates too), so that
# the machine's drift (10-25 % within minutes on these shared VMs) reaches both alike; a '#' line
# per round gives its two rates, their ratio and the round trip of a cache line between the two
# cores just before it (bench_engine's BM_LineRoundTrip: about 50 ns when the VM's vCPUs share a
# cache, 450 ns when they do not). Then one conventions.md line per thread count (medians), a ratio
# line (ratio of the medians; median, lowest and highest of the rounds' own ratios), and a bits line:
# h5diff of the stress series (/timeseries/stress) of the last round's two runs, which must be
# identical to the last bit. Exits 1 if they are not.
#   bench/threads.sh            N = 13500
#   bench/threads.sh N          another size (1688 uses the peer's packing; others bench/peer.sh's)
# Env: REPEAT (default 7), STEPS (default 2000), STRESS_EVERY (default 1000), BUILD (default build),
# PEER_DIR (default scenes/peer, as bench/peer.sh).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${BUILD:-$root/build}
n=${1:-13500}
steps=${STEPS:-2000}
repeat=${REPEAT:-7}
stress_every=${STRESS_EVERY:-1000}
[[ $n =~ ^[0-9]+$ ]] || { echo "threads.sh: N must be a particle count, not '$n'" >&2; exit 2; }
[[ -x $build/thicken ]] || { echo "build thicken first (make build)" >&2; exit 2; }
command -v h5diff >/dev/null || { echo "threads.sh: h5diff not found (run scripts/setup.sh: hdf5-tools)" >&2; exit 2; }
export PEER_CACHE=${PEER_CACHE:-${TMPDIR:-/tmp}/thicken-peer}
mkdir -p "$PEER_CACHE"

# The packing: the peer's own at 1688; for other sizes the one bench/peer.sh makes (with LAMMPS).
data=${PEER_DIR:-$root/scenes/peer}/packed-1688.data
if [[ $n != 1688 ]]; then
  data=$PEER_CACHE/packed-$n.data
  if [[ ! -s $data ]]; then
    SIZES=$n REPEAT=1 STEPS=10 "$root/bench/peer.sh" --thicken-only "$n" >/dev/null ||
      { echo "threads.sh: bench/peer.sh could not make a packing for N=$n" >&2; exit 2; }
  fi
fi
[[ -s $data ]] || { echo "threads.sh: no packing for N=$n ($data)" >&2; exit 2; }

out() { echo "$PEER_CACHE/threads-$n-$1.h5"; }
rate() {  # threads -> one run's particle-steps per second (the run's file kept for the bits check)
  local strain sample
  strain=$(awk -v s="$steps" 'BEGIN{printf "%.10g", s*5e-6*5}')
  sample=$(awk -v s="$stress_every" 'BEGIN{printf "%.10g", s*5e-6*5}')  # a sample at each evaluation
  "$build/thicken" run "$root/scenes/peer-1688.toml" --set system.init="\"$data\"" \
    --set run.strain="$strain" --set analysis.enabled=false --set output.stress_every="$stress_every" \
    --set output.sample_every="$sample" -o "$(out "$1")" --threads "$1" --quiet | awk '/throughput/{print $2}'
}
roundtrip_ns() {
  local b=$build/bench/bench_engine
  [[ -x $b ]] || { echo nan; return; }
  "$b" --benchmark_filter=BM_LineRoundTrip --benchmark_min_time=0.2 --benchmark_format=csv 2>/dev/null |
    awk -F, '/BM_LineRoundTrip/ {printf "%.0f\n", 1e9 / $7}'
}
median() { sort -g | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }
line_of() {  # threads rate -> the conventions.md line
  awk -v n="$n" -v t="$1" -v s="$steps" -v x="$2" \
    'BEGIN{printf "thicken N=%d threads=%d steps=%d wall_s=%.3f particle_steps_per_s=%.4g\n", n, t, s, n*s/x, x}'
}

one=() two=()
for ((r = 0; r < repeat; r++)); do
  rt=$(roundtrip_ns)
  if ((r % 2 == 0)); then one+=("$(rate 1)"); two+=("$(rate 2)"); else two+=("$(rate 2)"); one+=("$(rate 1)"); fi
  awk -v r="$r" -v a="${one[r]}" -v b="${two[r]}" -v rt="$rt" -v n="$n" \
    'BEGIN{printf "# N=%d round %d: threads=1 %.4g threads=2 %.4g ratio %.3f roundtrip_ns %s\n", n, r, a, b, b / a, rt}'
done
a=$(printf '%s\n' "${one[@]}" | median) b=$(printf '%s\n' "${two[@]}" | median)
line_of 1 "$a"
line_of 2 "$b"
paired=$(for ((r = 0; r < repeat; r++)); do awk -v a="${one[r]}" -v b="${two[r]}" 'BEGIN{print b / a}'; done | sort -g)
awk -v a="$a" -v b="$b" -v n="$n" -v p="$(echo $paired)" 'BEGIN{k = split(p, r, " ")
  printf "ratio N=%d threads=2/threads=1 %.3f rounds=%d paired_median=%.3f paired_min=%.3f paired_max=%.3f\n",
    n, b / a, k, r[int((k + 1) / 2)], r[1], r[k]}'
status=0
h5diff "$(out 1)" "$(out 2)" /timeseries/stress >/dev/null || status=$?
case $status in
  0) echo "bits N=$n /timeseries/stress threads=1 and threads=2: identical" ;;
  1) echo "bits N=$n /timeseries/stress threads=1 and threads=2: DIFFERENT ($(out 1), $(out 2))"; exit 1 ;;
  *) echo "threads.sh: h5diff could not compare $(out 1) and $(out 2)" >&2; exit 2 ;;
esac
