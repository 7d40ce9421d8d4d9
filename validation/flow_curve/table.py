#!/usr/bin/env python3
"""The flow-curve table and figure of validation/flow_curve.sh, from the runs it left in OUT.

  /usr/bin/python3 validation/flow_curve/table.py OUT [--strain-min 2] [--png OUT/flow_curve.png]

For each rate and engine: eta_r +- error over strain > strain_min, contacts per particle (the
contact network's 2E/N, thicken analyze on both engines' snapshots) and R_4 +- error (slab
criterion). thicken: OUT/thicken-<variant>-r<rate>.h5; LAMMPS: OUT/lammps-<newton>-r<rate>.log
(sxz every 0.01 strain) and OUT/lammps-<newton>-r<rate>.h5 (thicken analyze of its dump); more noise
seeds of a thicken point as OUT/thicken-<variant>-r<rate>-s<seed>.h5 (flow_curve.sh's SEEDS), combined
by combine(). Both
engines' eta_r errors come from the same estimator, here: the integrated autocorrelation time with
Sokal's automatic window (c = 10, as analysis/mean_error.hpp), error = sqrt(2 tau var / n). The last columns compare each
thicken variant with the peer it emulates (LAMMPS newton off; newton on for peer-newton-on): the
difference over the combined standard error.
"""
import argparse
import glob
import math
import os
import re
import sys

import h5py
import numpy as np


def tau_int(x, c=10.0):
    """Integrated autocorrelation time in samples, Sokal's window W >= c tau(W)."""
    x = np.asarray(x, float) - np.mean(x)
    n = len(x)
    if n < 4 or not np.any(x):
        return 0.5
    f = np.fft.rfft(x, 2 * n)
    acf = np.fft.irfft(f * np.conj(f))[:n] / (np.arange(n, 0, -1))
    rho = acf / acf[0]
    tau = 0.5
    for w in range(1, n):
        tau += rho[w]
        if w >= c * tau:
            break
    return max(tau, 0.5)


def estimate(x):
    x = np.asarray(x, float)
    if len(x) < 2:
        return float("nan"), float("nan")
    t = tau_int(x)
    return float(np.mean(x)), float(math.sqrt(2 * t * np.var(x, ddof=1) / len(x)))


def lammps_eta(log, rate, strain_min):
    """sxz / (eta0 rate) per thermo line with strain > strain_min (eta0: ETA0, as flow_curve.sh gives it)."""
    eta0 = float(os.environ.get("ETA0", "1"))
    vals, in_run = [], False
    for line in open(log):
        f = line.split()
        if f[:3] == ["Step", "Time", "v_sxz"]:
            in_run = True
            continue
        if in_run and line.startswith("Loop time"):
            break
        if in_run and len(f) == 3:
            try:
                t, sxz = float(f[1]), float(f[2])
            except ValueError:
                continue
            if rate * t > strain_min:
                vals.append(sxz / (eta0 * rate))
    return vals


def network(h5, strain_min):
    """Contacts per particle (mean of 2E/N) and R_4 +- error from an analysis group."""
    with h5py.File(h5, "r") as f:
        a = f["analysis"]
        s = a["strain"][()]
        deg = a["mean_degree"][()][s > strain_min]
        k4 = a["k4"].attrs
        return float(np.mean(deg)) if len(deg) else float("nan"), float(k4["R_mean"]), float(k4["R_error"])


def thicken_eta(h5, strain_min):
    with h5py.File(h5, "r") as f:
        ts = f["timeseries"]
        s = ts["strain"][()]
        return ts["eta_r"][()][s > strain_min]


def combine(runs):
    """Runs of one point with independent noise (OUT/...-r<rate>-s<seed>.h5): the error-weighted
    mean, its error at least the seeds' spread sd/sqrt(n) (as thicken fss and plot combine seeds);
    contacts and R_4 averaged."""
    if len(runs) == 1:
        return runs[0]
    eta = np.array([r[0] for r in runs]); err = np.array([r[1] for r in runs])
    w = 1 / err**2
    mean = float(np.sum(w * eta) / np.sum(w))
    e = max(float(math.sqrt(1 / np.sum(w))), float(np.std(eta, ddof=1) / math.sqrt(len(eta))))
    r4 = np.array([r[3] for r in runs])
    return (mean, e, float(np.mean([r[2] for r in runs])), float(np.mean(r4)),
            max(float(np.sqrt(np.sum(np.array([r[4] for r in runs])**2)) / len(runs)), float(np.std(r4, ddof=1) / math.sqrt(len(r4)))))


def label(engine, variant):
    if engine == "lammps":
        return f"LAMMPS peer (newton {variant})"
    return {"model": "thicken, model.md", "peer": "thicken, validation switches",
            "peer-newton-on": "thicken, switches but boundary noise"}.get(variant, f"thicken ({variant})")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("out")
    ap.add_argument("--strain-min", type=float, default=2.0)
    ap.add_argument("--png", default=None)
    o = ap.parse_args()
    if not os.path.isdir(o.out):
        sys.exit(f"table.py: {o.out}: no such folder")
    runs = {}  # (engine, variant) -> rate -> [(eta, err, contacts, R4, R4err), one per noise seed]
    for path in sorted(glob.glob(os.path.join(o.out, "*-r*.h5"))):
        m = re.match(r"(thicken|lammps)-(.+)-r([0-9.]+)(?:-s[0-9]+)?\.h5$", os.path.basename(path))
        if not m:
            continue
        engine, variant, rate = m.group(1), m.group(2), float(m.group(3))
        try:
            if engine == "thicken":
                eta, err = estimate(thicken_eta(path, o.strain_min))
            else:
                log = path[:-3] + ".log"
                eta, err = estimate(lammps_eta(log, rate, o.strain_min))
            c, r4, r4e = network(path, o.strain_min)
        except (OSError, KeyError) as e:
            print(f"# skipped {path}: {e}", file=sys.stderr)
            continue
        runs.setdefault((engine, variant), {}).setdefault(rate, []).append((eta, err, c, r4, r4e))
    rows = {k: {r: combine(v) for r, v in by_rate.items()} for k, by_rate in runs.items()}
    seeds = {k: {r: len(v) for r, v in by_rate.items()} for k, by_rate in runs.items()}
    if not rows:
        sys.exit(f"table.py: {o.out}: no finished points")
    series = sorted(rows, key=lambda k: (k[0] != "lammps", k[1]))
    peer = next((k for k in series if k[0] == "lammps"), None)
    rates = sorted({r for k in series for r in rows[k]})
    head = ["rate"]
    for e, v in series:
        head += [f"{e} {v}: eta_r", "contacts", "R_4"]
    # each thicken variant against the peer it emulates: peer-newton-on against LAMMPS' newton on
    def reference(k):
        return ("lammps", "on") if k[1] == "peer-newton-on" and ("lammps", "on") in rows else peer

    if peer:
        head += [f"({e} {v} - lammps {reference((e, v))[1]})/sigma" for e, v in series if e == "thicken"]
    print("| " + " | ".join(head) + " |")
    print("|" + " --- |" * len(head))
    for r in rates:
        cells = [f"{r:g}"]
        for k in series:
            if r in rows[k]:
                eta, err, c, r4, r4e = rows[k][r]
                n = seeds[k][r]
                cells += [f"{eta:.1f} +- {err:.1f}" + (f" ({n} seeds)" if n > 1 else ""), f"{c:.2f}", f"{r4:.2f} +- {r4e:.2f}"]
            else:
                cells += ["-", "-", "-"]
        if peer:
            for k in series:
                if k[0] != "thicken":
                    continue
                ref = reference(k)
                if r in rows[k] and r in rows[ref]:
                    a, b = rows[k][r], rows[ref][r]
                    cells.append(f"{(a[0] - b[0]) / math.hypot(a[1], b[1]):+.2f}")
                else:
                    cells.append("-")
        print("| " + " | ".join(cells) + " |")
    if o.png:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        fig, ax = plt.subplots(figsize=(6, 4.2))
        for k in series:
            rs = sorted(rows[k])
            # a series of a few rates only (newton on): points, no line through the rates between
            ax.errorbar(rs, [rows[k][r][0] for r in rs], yerr=[rows[k][r][1] for r in rs], marker="o" if k[0] == "lammps" else "s",
                        capsize=3, label=label(*k), ls="-" if len(rs) >= 4 else "none")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("shear rate (1/tau0)")
        ax.set_ylabel("eta_r (particle stress, solvent 1 not included)")
        ax.set_title(f"N = 1688, phi = 0.56, averages over strain > {o.strain_min:g}")
        ax.legend(fontsize=8)
        fig.tight_layout()
        fig.savefig(o.png, dpi=120)
        print(f"# figure: {o.png}", file=sys.stderr)


if __name__ == "__main__":
    main()
