#!/usr/bin/env bash
# thicken sweep --slurm on a real single-node Slurm cluster (Debian's slurm-wlm and munge, started
# here in a temporary folder): a 4-point sweep as one job array, one task cancelled (scancel) once
# its point has a checkpoint, the same --slurm command again (it submits only that point, which
# resumes), and the merged table equal to a local `thicken sweep` of the same points: every column
# bit for bit but the two that measure time (wall_s, particle_steps_per_s).
#
#   tests/slurm/test_slurm_sweep.sh [path/to/thicken]      (default: build/thicken)
#
# Exit 0 passed, 1 failed, 77 skipped (the reason on stderr): not root, Slurm not installable, or
# THICKEN_TEST_SLURM unset when run by ctest (the test installs packages and starts daemons).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
src=$(cd "$here/../.." && pwd)
thicken=$(realpath "${1:-$src/build/thicken}")
. "$here/slurm_cluster.sh"

if [ -n "${CTEST_SKIP_UNLESS_ASKED:-}" ] && [ -z "${THICKEN_TEST_SLURM:-}" ]; then
  slurm_skip "set THICKEN_TEST_SLURM=1 to run it (it installs slurm-wlm and munge and starts their daemons)"
fi
[ -x "$thicken" ] || { echo "FAIL: no thicken executable at $thicken" >&2; exit 1; }
start=$(date +%s)
slurm_install
work=$(mktemp -d /tmp/thicken-slurm-sweep.XXXXXX)
cleanup() {
  local code=$?
  if [ -n "${SLURM_CONF:-}" ]; then scancel --name "$job" 2>/dev/null || true; fi
  slurm_cluster_stop
  [ "$code" = 0 ] && rm -rf "$work" || echo "files kept in $work" >&2
}
job=thicken-slurm
trap cleanup EXIT
slurm_cluster_start 2

fail() { echo "FAIL: $*" >&2; exit 1; }
# Waits until no job of this sweep is queued or running (at most $1 seconds).
wait_for_jobs() {
  local i
  for i in $(seq "$1"); do
    [ -z "$(squeue -h -n "$job" -o %i)" ] && return 0
    sleep 1
  done
  squeue >&2
  fail "the sweep's jobs did not end within $1 s"
}

# The sweep: 4 points of 300 particles, 1 thread each, so 2 tasks at a time on the 2 CPUs.
sweep_file() {  # folder
  cat <<TOML
scene = "$src/scenes/quick.toml"
output = "$1"
threads = 1
jobs = 2
checkpoint_every = 0.05
[set]
system.N = 300
run.strain = 1.0
run.strain_min = 0.2
analysis.sample_every = 0.02
[grid]
flow.rate = [1, 5]
system.seed = [1, 2]
TOML
}
sweep_file "$work/local" >"$work/local.toml"
sweep_file "$work/cluster" >"$work/slurm.toml"

echo "== local sweep" >&2
"$thicken" sweep "$work/local.toml" --quiet

echo "== the sweep as a Slurm job array" >&2
array=$("$thicken" sweep "$work/slurm.toml" --slurm --time 00:30:00)
grep -qx '#SBATCH --array=0-3' "$work/cluster/slurm/array.sh" || fail "first array is not 0-3: $(grep array= "$work/cluster/slurm/array.sh")"
grep -qx '#SBATCH --cpus-per-task=1' "$work/cluster/slurm/array.sh" || fail "cpus-per-task is not the sweep's threads"
# Cancel task 0 once its point has a checkpoint (midway) and is still running.
victim=$("$thicken" sweep "$work/slurm.toml" --status | awk '$1 == 0 {print $2}')
for i in $(seq 300); do
  [ -f "$work/cluster/$victim.done" ] && fail "point $victim finished before it could be cancelled midway"
  [ -f "$work/cluster/$victim.h5.ckpt" ] && break
  sleep 0.2
done
[ -f "$work/cluster/$victim.h5.ckpt" ] || fail "point $victim wrote no checkpoint within 60 s"
sleep 2  # past its first checkpoint: the resume starts from one and redoes what followed it
[ -f "$work/cluster/$victim.done" ] && fail "point $victim finished before it could be cancelled midway"
scancel "${array}_0"
echo "cancelled task ${array}_0 ($victim)" >&2
wait_for_jobs 600
status=$("$thicken" sweep "$work/slurm.toml" --status)
echo "$status" >&2
echo "$status" | grep -q "3 done, 0 running, 1 interrupted, 0 failed, 0 not run" || fail "after the cancel: $status"
[ ! -e "$work/cluster/$victim.running" ] || fail "the cancelled task left its .running marker"
grep -q "^$victim,.*,interrupted," "$work/cluster/summary.csv" || fail "the table job did not list $victim as interrupted"

echo "== the same --slurm command again: only the cancelled point" >&2
"$thicken" sweep "$work/slurm.toml" --slurm --time 00:30:00 >/dev/null
grep -qx '#SBATCH --array=0' "$work/cluster/slurm/array.sh" || fail "resubmitted array is not just 0: $(grep array= "$work/cluster/slurm/array.sh")"
wait_for_jobs 600
grep -q "resuming $victim" "$work/cluster/slurm/"$job-*_0.log || fail "task 0 did not resume $victim from its checkpoint"
"$thicken" sweep "$work/slurm.toml" --status | grep -q "4 done, 0 running, 0 interrupted, 0 failed, 0 not run" ||
  fail "not every point done: $("$thicken" sweep "$work/slurm.toml" --status)"

echo "== the merged table equals the local sweep's" >&2
/usr/bin/python3 - "$work/local" "$work/cluster" <<'PY'
import csv, sys
import h5py, numpy as np
timing = {"wall_s", "particle_steps_per_s"}
local, cluster = sys.argv[1], sys.argv[2]
def rows(folder):
    with open(folder + "/summary.csv") as f:
        r = list(csv.DictReader(f))
    return [{k: v for k, v in row.items() if k not in timing} for row in r]
a, b = rows(local), rows(cluster)
assert len(a) == 4 and a == b, f"summary.csv differs:\n{a}\n{b}"
assert all(row["status"] == "ok" for row in a), a
with h5py.File(local + "/summary.h5") as fa, h5py.File(cluster + "/summary.h5") as fb:
    ga, gb = fa["points"], fb["points"]
    assert set(ga) == set(gb), (set(ga) ^ set(gb))
    for k in sorted(set(ga) - timing):
        x, y = ga[k][()], gb[k][()]
        # bit for bit, nan included
        assert x.tobytes() == y.tobytes(), f"summary.h5 /points/{k}: {x} != {y}"
    for k in ("name", "status", "stopped_on", "grid_keys"):
        assert ga.attrs[k] == gb.attrs[k], k
    n = len(set(ga) - timing)
print(f"summary equal: {len(a)} points, {n} columns of summary.h5 bit for bit")
PY
echo "PASS: thicken sweep --slurm (wall time $(($(date +%s) - start)) s)" >&2
