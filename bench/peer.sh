#!/usr/bin/env bash
# Side-by-side throughput of thicken and the LAMMPS peer on the peer scene (scenes/peer/):
# same packing, N, phi, rate 5, k0 1e7, dt 5e-6 and active terms (friction with history,
# lubrication, Stokes drag, Brownian noise on the lubrication modes).
# Prints one line per engine and configuration in the conventions.md format (medians of REPEAT runs,
# the two engines alternating run by run), then the ratio of the medians with the median, lowest and
# highest of the rounds' own ratios; a '#' line per round gives its rates and, at 2 threads, the
# round trip of a cache line between the two cores just before it (bench_engine's BM_LineRoundTrip).
#   bench/peer.sh                 N = 1688 and 13500, 1 and 2 threads/ranks, both engines
#   bench/peer.sh --thicken-only N   thicken alone at 2 threads on the peer scene of size N
#   bench/peer.sh --sheared [...]   the same, both engines starting from the peer's sheared state
#                                    instead of its packing (see below)
# From the packing the 2000 steps are a transient with few contacts (0.2 per particle at N = 1688);
# steady shear has ten times more, which costs thicken more than the peer. --sheared lets LAMMPS
# shear the packing for SHEAR_STEPS (default 40000 = 1 strain unit, where the box is orthogonal
# again) and caches that state (bench/peer-shear.lmp, $PEER_CACHE/sheared-N-STEPS.data); both
# engines then start from it without spring history, and thicken on the imposed flow rather than
# the file's velocities. Preparing it takes about a minute at N = 1688 and twelve at 13500.
# Env: SIZES (default "1688 13500"), STEPS (default 2000), REPEAT (default 3; the median is
# reported), BUILD (default build), STRESS_EVERY (default 1000): steps between thicken's stress
# evaluations. The peer evaluates its virial only for its thermo output (in.peer: thermo 1000), so
# 1000 is the like-for-like figure; STRESS_EVERY=1 is thicken's default scene cadence (a stress
# sample every step), which costs more.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
peer=${PEER_DIR:-$root/scenes/peer}
build=${BUILD:-$root/build}
steps=${STEPS:-2000}
repeat=${REPEAT:-3}
stress_every=${STRESS_EVERY:-1000}
shear_steps=${SHEAR_STEPS:-40000}
sheared=0
if [[ ${1:-} == --sheared ]]; then sheared=1; shift; fi
export PEER_CACHE=${PEER_CACHE:-${TMPDIR:-/tmp}/thicken-peer}
mkdir -p "$PEER_CACHE"

need_lammps() {
  command -v lmp >/dev/null && command -v mpirun >/dev/null && return
  sudo=""; [[ $(id -u) == 0 ]] || sudo=sudo
  $sudo apt-get update -qq && DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq lammps openmpi-bin >&2
}

box_of() { case $1 in 1688) echo 11.64 ;; 13500) echo 23.28 ;; 45563) echo 34.92 ;; *) echo "no peer box for N=$1" >&2; exit 2 ;; esac; }

data_of() {  # the packing both engines start from; the LAMMPS packer makes and caches it
  local n=$1
  if [[ $n == 1688 ]]; then echo "$peer/packed-1688.data"; return; fi
  local f=$PEER_CACHE/packed-$n.data
  if [[ ! -s $f ]]; then
    need_lammps
    lmp -in "$peer/in.pack" -var N "$n" -var L "$(box_of "$n")" -var seed 4242 -var out "$f" -log none -screen none
  fi
  echo "$f"
}

peer_vars=(-var rate 5 -var k0 1e7 -var dt 5e-6)  # in.peer's scene, as run-lammps.sh passes it

sheared_of() {  # the peer's state after shear_steps of shear from the packing; LAMMPS makes and caches it
  local n=$1 f=$PEER_CACHE/sheared-$1-$shear_steps.data
  if [[ ! -s $f ]]; then
    local packing
    packing=$(data_of "$n")
    need_lammps
    echo "peer.sh: shearing the N=$n packing for $shear_steps steps in LAMMPS (cached in $f)" >&2
    mpirun --allow-run-as-root --oversubscribe -np 2 lmp -in "$root/bench/peer-shear.lmp" -var peerdir "$peer" \
      -var data "$packing" "${peer_vars[@]}" -var nsteps "$shear_steps" -var out "$f.tmp" \
      -log none -screen none
    # thicken starts from orthogonal boxes: the tilt must be back at 0 (a whole number of strain units)
    awk -v n="$n" '/xy xz yz/ { for (k = 1; k <= 3; k++) if ($k + 0 != 0) { print "peer.sh: the sheared N=" n \
      " box has a tilt (" $0 "); SHEAR_STEPS must give a whole number of strain units" > "/dev/stderr"; exit 1 } }' "$f.tmp"
    mv "$f.tmp" "$f"
  fi
  echo "$f"
}

start_of() { if ((sheared)); then sheared_of "$1"; else data_of "$1"; fi; }

median() { sort -g | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }

thicken_rate() {  # N threads -> one run's particle-steps per second
  local n=$1 t=$2 strain sample
  strain=$(awk -v s="$steps" 'BEGIN{printf "%.10g", s*5e-6*5}')
  sample=$(awk -v s="$stress_every" 'BEGIN{printf "%.10g", s*5e-6*5}')  # a sample at each evaluation
  "$build/thicken" run "$root/scenes/peer-1688.toml" --set system.init="\"$(start_of "$n")\"" \
    --set run.strain="$strain" --set analysis.enabled=false --set output.stress_every="$stress_every" \
    --set output.sample_every="$sample" -o "$PEER_CACHE/thicken-$n-$t.h5" \
    --threads "$t" --quiet | awk '/throughput/{print $2}'
}

lammps_rate() {  # N ranks -> one run's particle-steps per second
  need_lammps
  if ((sheared)); then  # the peer's own script on another data file: in.peer as run-lammps.sh runs it
    local data log=$PEER_CACHE/peer-sheared-$1-$2.log
    data=$(sheared_of "$1")
    mpirun --allow-run-as-root --oversubscribe -np "$2" lmp -in "$peer/in.peer" -var data "$data" \
      "${peer_vars[@]}" -var nsteps "$steps" -log "$log" -screen none
    awk -v n="$1" -v s="$steps" '/^Loop time/ {printf "%.4g\n", n * s / $4}' "$log"
    return
  fi
  [[ $1 == 1688 ]] || data_of "$1" >/dev/null
  bash "$peer/run-lammps.sh" "$1" "$(box_of "$1")" "$2" "$steps" | sed 's/.*particle_steps_per_s=//'
}

roundtrip_ns() {  # how long a cache line takes from one core to the other and back, now (or nan)
  local b=$build/bench/bench_engine
  [[ -x $b ]] || { echo nan; return; }
  "$b" --benchmark_filter=BM_LineRoundTrip --benchmark_min_time=0.2 --benchmark_format=csv 2>/dev/null |
    awk -F, '/BM_LineRoundTrip/ {printf "%.0f\n", 1e9 / $7}'
}

line_of() {  # engine N threads rate -> the conventions.md line
  awk -v e="$1" -v n="$2" -v t="$3" -v s="$steps" -v x="$4" \
    'BEGIN{printf "%s N=%d threads=%d steps=%d wall_s=%.3f particle_steps_per_s=%.4g\n", e, n, t, s, n*s/x, x}'
}

[[ -x $build/thicken ]] || { echo "build thicken first (make build)" >&2; exit 2; }
if [[ ${1:-} == --thicken-only ]]; then
  start_of "${2:?N}" >/dev/null  # made (and checked) before any timing
  rates=(); for ((r = 0; r < repeat; r++)); do rates+=("$(thicken_rate "${2:?N}" 2)"); done
  line_of thicken "$2" 2 "$(printf '%s\n' "${rates[@]}" | median)"
  exit 0
fi
# The two engines alternate run by run, so that the machine's drift (10-25 % within minutes on
# these shared VMs) reaches both medians alike.
for n in ${SIZES:-1688 13500}; do start_of "$n" >/dev/null; done
((sheared)) && echo "# both engines start from the peer's state after $shear_steps steps of shear from the packing"
for n in ${SIZES:-1688 13500}; do
  for t in 1 2; do
    th=() lm=()
    for ((r = 0; r < repeat; r++)); do
      rt=$( ((t > 1)) && roundtrip_ns || echo -)
      th+=("$(thicken_rate "$n" "$t")")
      lm+=("$(lammps_rate "$n" "$t")")
      # The VM's two vCPUs move between host cores that share a cache and cores that do not (a
      # round trip of 50 or 450 ns): which one a round ran on matters to both engines at 2 threads.
      awk -v r="$r" -v a="${th[r]}" -v b="${lm[r]}" -v rt="$rt" -v n="$n" -v t="$t" \
        'BEGIN{printf "# N=%d threads=%d round %d: thicken %.4g lammps %.4g ratio %.2f roundtrip_ns %s\n", n, t, r, a, b, a / b, rt}'
    done
    a=$(printf '%s\n' "${th[@]}" | median) b=$(printf '%s\n' "${lm[@]}" | median)
    line_of thicken "$n" "$t" "$a"
    line_of lammps "$n" "$t" "$b"
    # Each round's own ratio too (the two runs seconds apart): their median and range say how far
    # the machine's drift moves the ratio of the medians.
    paired=$(for ((r = 0; r < repeat; r++)); do awk -v a="${th[r]}" -v b="${lm[r]}" 'BEGIN{print a / b}'; done | sort -g)
    awk -v a="$a" -v b="$b" -v n="$n" -v t="$t" -v p="$(echo $paired)" 'BEGIN{k = split(p, r, " ")
      printf "ratio N=%d threads=%d thicken/lammps=%.2f rounds=%d paired_median=%.2f paired_min=%.2f paired_max=%.2f\n",
        n, t, a / b, k, r[int((k + 1) / 2)], r[1], r[k]}'
  done
done
