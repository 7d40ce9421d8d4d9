# The flow curve's state points, shared by both engines' halves of validation/flow_curve.sh.
# dt = 1e-5 sqrt(5/rate), capped at 2e-5: twice thicken's auto dt (work_precision: 2 % in eta_r at
# 2 dt_auto, under the statistical error), the same steps per contact period at every rate.
# DT_FACTOR (1) scales it: a smaller lubrication.delta stiffens the squeeze dashpots, and the
# explicit step needs dt below 2 mu_m / sum C (docs/numerics.md); 0.6 for delta = 3e-4.
RATES_LIST=${RATES:-"0.5 1 2 3 4 5 6 8 10 20"}
STRAIN=${STRAIN:-10}
point_steps() {  # rate -> dt, steps for STRAIN, steps per 0.01 strain (thermo), per 0.05 strain (dump)
  awk -v r="$1" -v s="$STRAIN" -v f="${DT_FACTOR:-1}" 'BEGIN {
    dt = 1e-5 * sqrt(5 / r); if (dt > 2e-5) dt = 2e-5; dt *= f;
    printf "%.6g %d %d %d\n", dt, int(s / (r * dt) + 0.5), int(0.01 / (r * dt) + 0.5), int(0.05 / (r * dt) + 0.5) }'
}
