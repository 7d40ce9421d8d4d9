#!/usr/bin/env bash
# What each model choice that differs between scenes/quick.toml and the peer scene does to eta_r:
# the pair noise (thermal.lubrication_noise), LAMMPS' pump coefficient (lubrication.pump), LAMMPS'
# extra squeeze log (lubrication.squeeze_log) and the time step, one at a time on quick.toml, at
# RATES (default "1 2 5"), STRAIN (4) strain units from the same packing, averages over strain > 1.
# Prints a markdown table: variant, rate, eta_r +- error, contacts per particle, R_4.
#   validation/model_choices.sh [OUT]     Env: BUILD (build), THREADS (2), RATES, STRAIN, VARIANTS
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
out=$(mkdir -p "${1:-model-choices}" && cd "${1:-model-choices}" && pwd)
build=${BUILD:-$root/build}
[[ -x $build/thicken ]] || { echo "model_choices.sh: no $build/thicken: build first (make build)" >&2; exit 2; }
declare -A sets=(
  [default]=""
  [no_pair_noise]="--set thermal.lubrication_noise=false"
  [pump_lammps]="--set lubrication.pump=lammps"
  [squeeze_log]="--set lubrication.squeeze_log=true"
  [dt_x2]="--set integrator.safety=0.07"
  [dt_half]="--set integrator.safety=0.0175"
)
variants=${VARIANTS:-"default no_pair_noise pump_lammps squeeze_log dt_x2 dt_half"}
echo "| variant | rate | dt | eta_r | contacts/particle | R_4 |"
echo "| --- | --- | --- | --- | --- | --- |"
for v in $variants; do
  for rate in ${RATES:-1 2 5}; do
    f=$out/$v-r$rate.h5
    [[ -s $f.txt ]] || "$build/thicken" run "$root/scenes/quick.toml" --quiet --threads "${THREADS:-2}" -o "$f" \
      --set flow.rate="$rate" --set run.strain="${STRAIN:-4}" ${sets[$v]} > "$f.txt" 2>&1
    /usr/bin/python3 - "$f" "$v" "$rate" <<'PY'
import sys, h5py
f, v, rate = sys.argv[1:]
with h5py.File(f, "r") as h:
    s, k4 = h["summary"].attrs, h["analysis/k4"].attrs
    print(f"| {v} | {rate} | {s['dt']:.3g} | {s['eta_r_mean']:.1f} +- {s['eta_r_error']:.1f} | "
          f"{s['mean_contacts_mean']:.2f} | {k4['R_mean']:.2f} +- {k4['R_error']:.2f} |")
PY
  done
done
