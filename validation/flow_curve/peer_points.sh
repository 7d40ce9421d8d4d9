#!/usr/bin/env bash
# The LAMMPS half of validation/flow_curve.sh: one single-rank run per rate, JOBS at a time, into OUT.
# Each point: OUT/lammps-<newton>-r<rate>.{log,dump}. Env: RATES, STRAIN (10), NEWTON (off), JOBS (2),
# DELTA (thicken's lubrication.delta, 1e-3: in.peer's cut_inner 1.0005 = 1 + DELTA a/d), ETA0 (1)
# K0 (1e7) and DAMPING (0): the solvent viscosity, k = K0 rate and the contact dashpot's damping ratio.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
source "$here/points.sh"
out=${1:?OUT}; mkdir -p "$out"
peer=${PEER_DIR:-$here/../../scenes/peer}
newton=${NEWTON:-off}
cut_inner=$(awk -v d="${DELTA:-1e-3}" 'BEGIN { printf "%.10g", 1 + d / 2 }')
run_point() {
  local rate=$1 dt steps thermo dumpevery
  read -r dt steps thermo dumpevery < <(point_steps "$rate")
  local base=$out/lammps-$newton-r$rate
  [[ -s $base.done ]] && return 0
  lmp -in "$here/peer-flow.lmp" -var data "$peer/packed-1688.data" -var rate "$rate" -var k0 "${K0:-1e7}" -var eta0 "${ETA0:-1}" -var damping "${DAMPING:-0}" \
    -var dt "$dt" -var nsteps "$steps" -var thermo "$thermo" -var dumpevery "$dumpevery" \
    -var dump "$base.dump" -var newton "$newton" -var cut_inner "$cut_inner" -var seed 20231 -log "$base.log" -screen none ||
    { echo "peer_points.sh: lmp failed or was killed at rate $rate (see $base.log): not marked done" >&2; return 1; }
  date -u +%FT%TZ > "$base.done"  # only a finished run: a killed one is run again
}
export -f run_point point_steps; export out here peer newton cut_inner STRAIN ETA0 K0 DAMPING
printf '%s\n' $RATES_LIST | xargs -P "${JOBS:-2}" -I{} bash -c 'run_point {}'
