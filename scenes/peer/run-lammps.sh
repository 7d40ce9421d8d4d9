#!/usr/bin/env bash
# The peer scene in Debian's LAMMPS, timed: prints one benchmark line (docs: the conventions' format).
#   scenes/peer/run-lammps.sh N L RANKS NSTEPS [rate k0 dt]     e.g. run-lammps.sh 1688 11.64 1 2000
# N = 1688 starts from packed-1688.data; other sizes are packed once with in.pack and kept in
# $PEER_CACHE (default thicken-peer in the temporary folder). Needs lammps and openmpi-bin.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
N=${1:?N} L=${2:?L} ranks=${3:-1} nsteps=${4:-2000} rate=${5:-5} k0=${6:-1e7} dt=${7:-5e-6}
cache=${PEER_CACHE:-${TMPDIR:-/tmp}/thicken-peer}
mkdir -p "$cache"
if [[ $N == 1688 ]]; then
  data=$here/packed-1688.data
else
  data=$cache/packed-$N.data
  [[ -s $data ]] || lmp -in "$here/in.pack" -var N "$N" -var L "$L" -var seed 4242 -var out "$data" -log none -screen none
fi
log=$cache/peer-$N-$ranks.log
mpirun --allow-run-as-root --oversubscribe -np "$ranks" lmp -in "$here/in.peer" -var data "$data" -var rate "$rate" \
  -var k0 "$k0" -var dt "$dt" -var nsteps "$nsteps" -log "$log" -screen none
wall=$(awk '/^Loop time/ {print $4}' "$log")
awk -v n="$N" -v s="$nsteps" -v t="$wall" -v r="$ranks" \
  'BEGIN { printf "lammps N=%d threads=%d steps=%d wall_s=%.3f particle_steps_per_s=%.4g\n", n, r, s, t, n * s / t }'
