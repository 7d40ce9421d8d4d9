#!/usr/bin/env bash
# Regenerates scenes/peer/packed-1688.data, the packing the peer scene starts from, with Debian's
# LAMMPS (1 rank, so the result does not depend on a domain split): N = 1688, L = 11.64, seed 4242.
#   scenes/peer/make_packing.sh [OUT]      (default scenes/peer/packed-1688.data)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
out=${1:-$here/packed-1688.data}
command -v lmp >/dev/null || { echo "make_packing.sh: no lmp: apt-get install lammps" >&2; exit 2; }
lmp -in "$here/in.pack" -var N 1688 -var L 11.64 -var seed 4242 -var out "$out" -log none -screen none
echo "$out"
