#!/usr/bin/python3
"""Do the reported errors cover the spread of independent trajectories?

Runs K independent seeds of one state point with the thicken binary,

    build/thicken run SCENE --set system.seed=S --set system.N=N --set flow.rate=R
                  --set run.strain=X --set run.strain_min=Y -o DIR/seed-S.h5 --threads T

reads each file's /summary (eta_r_mean, eta_r_error, eta_r_n_eff, eta_r_converged) and the R, P,
S and S_max averages of /analysis/k<K> (K = --k, default 4), and prints a markdown table: every
seed's mean +- error, then per quantity the spread of the means (their standard deviation), the
mean reported error, and chi^2/dof of the seeds about their error-weighted mean with its 95 % range
(scipy.stats.chi2). If the errors are right, the spread matches the mean error and chi^2/dof lies in
the range (it does by chance in 95 % of such experiments; with few seeds the range is wide).

    /usr/bin/python3 validation/seed_coverage.py --N 1688 --rate 5 --strain 40 --strain-min 5 --seeds 6 --jobs 2
    /usr/bin/python3 validation/seed_coverage.py --N 200 --strain 1 --strain-min 0.2 --seeds 4   # seconds

Existing outputs in --dir are read, not rerun, with --reuse (so a long experiment can be extended by
more seeds). Runs get OMP_WAIT_POLICY=passive (on a shared machine libgomp's spinning is much slower).
Exit 0 when the table was made, 1 when a run failed.
"""
import argparse
import concurrent.futures
import math
import os
import subprocess
import sys

import h5py
import numpy as np
from scipy.stats import chi2

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def parse():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--binary", default=os.path.join(ROOT, "build", "thicken"))
    p.add_argument("--scene", default=os.path.join(ROOT, "scenes", "quick.toml"))
    p.add_argument("--N", type=int, default=None, help="system.N (default: the scene's)")
    p.add_argument("--rate", type=float, default=5.0, help="flow.rate")
    p.add_argument("--strain", type=float, default=4.0, help="run.strain")
    p.add_argument("--strain-min", type=float, default=1.0, help="run.strain_min")
    p.add_argument("--seeds", type=int, default=4, help="K, the number of independent seeds")
    p.add_argument("--first-seed", type=int, default=1)
    p.add_argument("--jobs", type=int, default=1, help="runs at the same time")
    p.add_argument("--threads", type=int, default=1, help="threads per run")
    p.add_argument("--k", type=int, default=4, help="the k of the cluster statistics")
    p.add_argument("--set", action="append", default=[], help="more scene overrides, table.key=value")
    p.add_argument("--dir", default="/tmp/thicken-seed-coverage", help="where the runs' files go")
    p.add_argument("--reuse", action="store_true", help="read existing outputs instead of rerunning")
    a = p.parse_args()
    if a.seeds < 2:
        p.error("--seeds must be at least 2 (a spread needs two trajectories)")
    if a.rate <= 0:
        p.error("--rate must be > 0 (eta_r is undefined at rate 0)")
    return a


def command(a, seed, out):
    sets = [f"system.seed={seed}", f"flow.rate={a.rate:g}", f"run.strain={a.strain:g}",
            f"run.strain_min={a.strain_min:g}"] + ([f"system.N={a.N}"] if a.N else []) + a.set
    cmd = [a.binary, "run", a.scene, "--quiet", "--threads", str(a.threads), "-o", out]
    for s in sets:
        cmd += ["--set", s]
    return cmd


def run(a, seed):
    out = os.path.join(a.dir, f"seed-{seed}.h5")
    if a.reuse and os.path.exists(out):
        return seed, out, 0, ""
    env = dict(os.environ, OMP_WAIT_POLICY=os.environ.get("OMP_WAIT_POLICY", "passive"))
    r = subprocess.run(command(a, seed, out), capture_output=True, text=True, env=env)
    with open(out + ".log", "w") as log:
        log.write(r.stdout + r.stderr)
    return seed, out, r.returncode, (r.stdout + r.stderr).strip().splitlines()[-1:] if r.returncode else ""


# (label, HDF5 group, attribute prefix)
def quantities(k):
    g = f"analysis/k{k}"
    return [("eta_r", "summary", "eta_r"), (f"R_{k}", g, "R"), (f"P_{k}", g, "P"), (f"S_{k}", g, "S"),
            (f"S_max_{k}", g, "S_max")]


def read(path, k):
    """{label: (mean, error, samples, converged or None)}; missing groups give None."""
    got = {}
    with h5py.File(path, "r") as f:
        for label, group, name in quantities(k):
            if group not in f or f"{name}_mean" not in f[group].attrs:
                got[label] = None
                continue
            at = f[group].attrs
            conv = None
            if f"{name}_converged" in at:
                conv = bool(at[f"{name}_converged"])
            elif f"{name}_method" in at:
                conv = "not converged" not in str(at[f"{name}_method"])
            got[label] = (float(at[f"{name}_mean"]), float(at[f"{name}_error"]), int(at[f"{name}_samples"]), conv)
        got["status"] = str(f["summary"].attrs.get("status", "?"))
        got["n_eff"] = float(f["summary"].attrs.get("eta_r_n_eff", float("nan")))
    return got


def fmt(m, e):
    return f"{m:.4g} +- {e:.2g}"


def spread_stats(values):
    """values: list of (mean, error). Spread, mean error, chi^2/dof about the weighted mean, 95 % range."""
    m = np.array([v[0] for v in values])
    e = np.array([v[1] for v in values])
    dof = len(m) - 1
    lo, hi = chi2.ppf(0.025, dof) / dof, chi2.ppf(0.975, dof) / dof
    spread = float(np.std(m, ddof=1))
    if np.any(e <= 0):
        return spread, float(np.mean(e)), None, None, (lo, hi)
    w = 1 / e**2
    mw = float(np.sum(w * m) / np.sum(w))
    c = float(np.sum(w * (m - mw) ** 2) / dof)
    return spread, float(np.mean(e)), mw, c, (lo, hi)


def main():
    a = parse()
    if not os.access(a.binary, os.X_OK):
        sys.exit(f"seed_coverage: {a.binary}: no thicken binary (build it, or give --binary)")
    os.makedirs(a.dir, exist_ok=True)
    seeds = list(range(a.first_seed, a.first_seed + a.seeds))
    print(f"seed_coverage: {a.seeds} seeds of {os.path.relpath(a.scene, ROOT)}"
          f"{f' N {a.N}' if a.N else ''}, rate {a.rate:g}, strain {a.strain:g}, averages over strain > "
          f"{a.strain_min:g}; files in {a.dir}", file=sys.stderr)
    print("  e.g. " + " ".join(command(a, seeds[0], os.path.join(a.dir, f"seed-{seeds[0]}.h5"))), file=sys.stderr)
    results, failed = {}, []
    with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, a.jobs)) as pool:
        for seed, out, code, msg in pool.map(lambda s: run(a, s), seeds):
            if code != 0:
                failed.append(seed)
                print(f"seed {seed}: exit {code}: {' '.join(msg)} (log {out}.log)", file=sys.stderr)
            else:
                results[seed] = read(out, a.k)
    if len(results) < 2:
        sys.exit("seed_coverage: fewer than two runs finished: no spread to compare")
    labels = [q[0] for q in quantities(a.k)]
    print(f"| seed | {' | '.join(labels)} | n_eff (eta_r) |")
    print("|" + " --- |" * (len(labels) + 2))
    for seed in sorted(results):
        r = results[seed]
        cells = []
        for lab in labels:
            v = r[lab]
            cells.append("-" if v is None or v[2] == 0 else fmt(v[0], v[1]) + ("" if v[3] in (True, None) else " (nc)"))
        print(f"| {seed} | {' | '.join(cells)} | {r['n_eff']:.3g} |")
    rows = {"spread (sd of the means)": [], "mean reported error": [], "weighted mean": [],
            "chi^2/dof about it": [], "95 % range of chi^2/dof": []}
    for lab in labels:
        vals = [results[s][lab][:2] for s in sorted(results) if results[s][lab] and results[s][lab][2] > 0]
        if len(vals) < 2:
            for key in rows:
                rows[key].append("-")
            continue
        spread, err, mw, c, (lo, hi) = spread_stats(vals)
        rows["spread (sd of the means)"].append(f"{spread:.3g}")
        rows["mean reported error"].append(f"{err:.3g}")
        rows["weighted mean"].append("-" if mw is None else f"{mw:.4g}")
        rows["chi^2/dof about it"].append("- (an error is 0)" if c is None else f"{c:.3g}")
        rows["95 % range of chi^2/dof"].append(f"{lo:.3g} - {hi:.3g}")
    for key, cells in rows.items():
        print(f"| {key} | {' | '.join(cells)} | |")
    nc = [s for s in results if results[s]["eta_r"] and results[s]["eta_r"][3] is False]
    print(f"\n{len(results)} seeds; (nc) = the run's own estimate says \"not converged: run longer\""
          + (f" (eta_r: seeds {', '.join(map(str, sorted(nc)))})" if nc else "") + "; chi^2/dof has "
          f"{len(results) - 1} degrees of freedom.")
    if failed:
        print(f"failed seeds: {', '.join(map(str, failed))}")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
