#!/usr/bin/env bash
# The flow curve of the peer scene (N = 1688 from scenes/peer/packed-1688.data), thicken and the
# LAMMPS peer side by side: rates 0.5 .. 20, STRAIN (10) strain units each, averages over strain >
# STRAIN_MIN (2), the same dt in both (validation/flow_curve/points.sh). thicken runs twice: as model.md
# says ("model") and with the [validation] switches that reproduce the peer's artefacts ("peer";
# docs/validation.md; VARIANTS=peer-newton-on: all but validation.boundary_noise, to set against
# NEWTON=on). Prints the table of validation/flow_curve/table.py and writes OUT/flow_curve.png.
#   validation/flow_curve.sh [OUT]          (default OUT = flow-curve)
# Env: RATES, STRAIN, STRAIN_MIN, JOBS (2: single-threaded points at a time), BUILD (build),
#      VARIANTS ("model peer"), PEER (1; 0 = thicken only), NEWTON (off, as in.peer; "on" too:
#      NEWTON="off on"), SEEDS (more noise seeds of thicken's points, e.g. "2 3 4 5": system.seed,
#      the same packing; combined by thicken summary), DELTA (lubrication.delta of every point,
#      1e-3; the peer's cut_inner follows: 1 + DELTA/2), ETA0 (drag.eta0, 1; the peer's eta_r =
#      sxz / (ETA0 rate)), K0 (contact.k0, 1e7) and DAMPING (contact.damping_ratio, 0; gran/hooke's
#      gamma_n = 2 DAMPING sqrt(2 kn) in the peer) of both engines. Finished points are kept and
#      skipped, so an interrupted call resumes.
# Cost on 2 cores: thicken about 5 minutes per variant, LAMMPS about an hour.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/.." && pwd)
out=$(mkdir -p "${1:-flow-curve}" && cd "${1:-flow-curve}" && pwd)
build=${BUILD:-$root/build}
export STRAIN=${STRAIN:-10}
strain_min=${STRAIN_MIN:-2}
source "$here/flow_curve/points.sh"
[[ -x $build/thicken ]] || { echo "flow_curve.sh: no $build/thicken: build first (make build)" >&2; exit 2; }

if [[ ${PEER:-1} == 1 ]]; then
  command -v lmp >/dev/null || { echo "flow_curve.sh: no lmp: apt-get install lammps openmpi-bin" >&2; exit 2; }
  for newton in ${NEWTON:-off}; do
    NEWTON=$newton RATES="$RATES_LIST" "$here/flow_curve/peer_points.sh" "$out"
    for rate in $RATES_LIST; do  # the peer's contact network and eta_r: thicken analyze of its dump and log
      base=$out/lammps-$newton-r$rate
      # a finished run only (its log ends with 'Loop time'); analysed at every call (seconds)
      [[ -s $base.done ]] || continue
      read -r dt _ < <(point_steps "$rate")
      "$build/thicken" analyze "$base.dump" --rate "$rate" --dt "$dt" --strain-min "$strain_min" \
        --stress-log "$base.log" --eta0 "${ETA0:-1}" -o "$base.h5" >/dev/null
    done
  done
fi

thicken_point() {  # variant rate [seed]: without a seed the scene's own (its noise), else system.seed
  local variant=$1 rate=$2 seed=${3:-} dt
  read -r dt _ < <(point_steps "$rate")
  local file=$out/thicken-$variant-r$rate${seed:+-s$seed}.h5 on=false boundary=false
  case $variant in  # model: none; peer: every switch; peer-newton-on: all but the boundary noise
    peer) on=true boundary=true ;;
    peer-newton-on) on=true ;;
  esac
  [[ -s $file.done ]] && return 0
  "$build/thicken" run "$root/scenes/peer-1688.toml" --quiet --threads 1 -o "$file" ${seed:+--set system.seed=$seed} \
    --set flow.rate="$rate" --set integrator.dt="$dt" --set lubrication.delta="${DELTA:-1e-3}" --set drag.eta0="${ETA0:-1}" --set contact.k0="${K0:-1e7}" --set contact.damping_ratio="${DAMPING:-0}" --set run.strain="$STRAIN" --set run.strain_min="$strain_min" \
    --set validation.lammps_rotation=$on --set validation.boundary_noise=$boundary \
    --set validation.one_body_stresslet=$on --set validation.unsymmetrised_xz=$on \
    --set validation.gap_clamp=$on --set validation.contact_point_flow=$on \
    --set validation.friction_cap_with_dashpot=$on > "$file.txt" 2>&1 ||
    { echo "flow_curve.sh: thicken failed at $variant rate $rate (see $file.txt): not marked done" >&2; return 1; }
  date -u +%FT%TZ > "$file.done"  # only a finished point
}
export -f thicken_point point_steps; export out build root STRAIN strain_min DELTA ETA0 K0 DAMPING
for variant in ${VARIANTS:-model peer}; do
  printf '%s\n' $RATES_LIST | xargs -P "${JOBS:-2}" -I{} bash -c "thicken_point $variant {}"
  for seed in ${SEEDS:-}; do  # more noise seeds of every rate, combined by table.py
    printf '%s\n' $RATES_LIST | xargs -P "${JOBS:-2}" -I{} bash -c "thicken_point $variant {} $seed"
  done
done
/usr/bin/python3 "$here/flow_curve/table.py" "$out" --thicken "$build/thicken" --png "$out/flow_curve.png"
