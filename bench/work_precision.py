#!/usr/bin/python3
"""Error against run time for thicken's integrators (issue 5, section 1).

For rates 1, 5 and 20 (N = 1688, phi = 0.56, common start from the packing, noise off) each
integrator runs at dt = dt_auto x 4, 2, 1, 1/2, 1/4, 1/8. Per run: the wall time, the error of
<eta_r> over the strain window [0, window] against the finest dt, and the RMS error of the particle
positions after 0.1 strain against the finest dt. A second part gives the standard error of
<eta_r> (blocking) against the strain simulated, for a run with noise at dt_auto and rate 5.

    /usr/bin/python3 bench/work_precision.py            # full: about 6 minutes on 2 cores
    /usr/bin/python3 bench/work_precision.py --quick    # smoke run: N = 400, short windows

Writes bench/work_precision/results.md and bench/work_precision/work_precision.png (or --out DIR).
"""
import argparse
import math
import os
import subprocess
import sys

import h5py
import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
FACTORS = [4, 2, 1, 0.5, 0.25, 0.125]
INTEGRATORS = ["verlet"]  # the others of issue 5 join here when they exist


def thicken(args):
    exe = os.path.join(ROOT, "build", "thicken")
    return subprocess.run([exe, "run"] + args + ["--quiet"], capture_output=True, text=True)


def auto_dt(scene, sets):
    out = "/tmp/thicken-wp-probe.h5"
    r = thicken([scene] + sets + ["--set", "run.strain=1e-6", "-o", out])
    if r.returncode != 0:
        sys.exit("probe failed: " + r.stdout + r.stderr)
    with h5py.File(out, "r") as f:
        return float(f["summary"].attrs["dt"])


def le_rms(a, b, L, offset):
    """RMS distance between two position sets (N x 3) under the Lees-Edwards minimum image."""
    d = b - a
    up = d[:, 2] > L[2] / 2
    down = d[:, 2] < -L[2] / 2
    d[up, 2] -= L[2]
    d[up, 0] -= offset
    d[down, 2] += L[2]
    d[down, 0] += offset
    for k in (0, 1):
        d[:, k] -= L[k] * np.round(d[:, k] / L[k])
    return float(np.sqrt(np.mean(np.sum(d * d, axis=1))))


def blocking_error(x):
    """Largest naive standard error over blocking levels with at least 16 blocks (Flyvbjerg-Petersen)."""
    x = np.asarray(x, float)
    best = 0.0
    while len(x) >= 16:
        best = max(best, x.std(ddof=1) / math.sqrt(len(x)))
        x = 0.5 * (x[: len(x) // 2 * 2 : 2] + x[1 : len(x) // 2 * 2 : 2])
    return best


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--out", default=os.path.join(ROOT, "bench", "work_precision"))
    ap.add_argument("--rates", default="1,5,20")
    ap.add_argument("--stat-strain", type=float, default=2.0)
    a = ap.parse_args()
    scene = os.path.join(ROOT, "bench", "work_precision", "base.toml")
    base = []
    window = 0.3
    if a.quick:
        base = ["--set", "system.N=400", "--set", "run.strain=0.1", "--set", "output.trajectory_every=0.05"]
        window, a.stat_strain = 0.1, 0.3
    rates = [float(r) for r in a.rates.split(",")]
    os.makedirs(a.out, exist_ok=True)
    rows = []
    for integ in INTEGRATORS:
        for rate in rates:
            sets = base + ["--set", f"flow.rate={rate}", "--set", f"integrator.type=\"{integ}\""]
            dt0 = auto_dt(scene, sets)
            runs = []
            for f in FACTORS:
                out = os.path.join("/tmp", f"thicken-wp-{integ}-{rate}-{f}.h5")
                r = thicken([scene] + sets + ["--set", f"integrator.dt={dt0 * f!r}", "-o", out])
                runs.append((f, dt0 * f, r.returncode, out))
                print(f"{integ} rate {rate} dt {dt0 * f:.3g}: exit {r.returncode}", file=sys.stderr)
            ref = h5py.File(runs[-1][3], "r")
            ref_eta = float(np.mean(ref["timeseries/eta_r"][:]))
            ref_pos = ref["particles/all/position/value"][0].reshape(-1, 3)
            L = ref["particles/all/box/edges"][0]
            off = float(ref["particles/all/box/le_offset"][0])
            for f, dt, code, out in runs:
                if code != 0:
                    rows.append((integ, rate, f, dt, math.nan, math.nan, math.nan, math.nan, "exit %d" % code))
                    continue
                with h5py.File(out, "r") as h:
                    eta = h["timeseries/eta_r"][:]
                    wall = float(h["summary"].attrs["wall_s"])
                    pos = h["particles/all/position/value"][0].reshape(-1, 3)
                    rows.append((integ, rate, f, dt, wall, abs(float(np.mean(eta)) - ref_eta),
                                 le_rms(ref_pos, pos, L, off), blocking_error(eta), "ok"))
    # statistical side: SE of <eta_r> against strain simulated, with noise, dt_auto, rate 5
    stat_out = "/tmp/thicken-wp-stat.h5"
    r = thicken([scene] + base + ["--set", "flow.rate=5", "--set", "thermal.kT=1", "--set",
                                  f"run.strain={a.stat_strain}", "--set", "output.trajectory_every=0", "-o", stat_out])
    stat = []
    if r.returncode == 0:
        with h5py.File(stat_out, "r") as h:
            s, eta = h["timeseries/strain"][:], h["timeseries/eta_r"][:]
            start = s[-1] * 0.25  # the first quarter is the start-up transient
            for frac in (0.25, 0.5, 0.75, 1.0):
                sel = (s > start) & (s <= start + frac * (s[-1] - start))
                if sel.sum() >= 16:
                    stat.append((float(s[sel][-1] - start), float(np.mean(eta[sel])), blocking_error(eta[sel])))

    with open(os.path.join(a.out, "results.md"), "w") as md:
        md.write(f"# Work-precision results ({'quick' if a.quick else 'full'})\n\n")
        md.write(f"Command: `/usr/bin/python3 bench/work_precision.py{' --quick' if a.quick else ''}`. Noise off, common "
                 f"start from the packing; errors against the finest dt (dt_auto/8); <eta_r> over strain [0, {window}]; "
                 "positions after 0.1 strain (0.05 with --quick). stat. error = blocking standard error of that "
                 "<eta_r>, for scale.\n\n")
        md.write("| integrator | rate | dt / dt_auto | dt | wall s | error <eta_r> | RMS position error (d) | stat. error | status |\n")
        md.write("|---|---|---|---|---|---|---|---|---|\n")
        for row in rows:
            md.write("| {} | {:g} | {:g} | {:.3g} | {:.3g} | {:.3g} | {:.3g} | {:.3g} | {} |\n".format(*row))
        md.write("\n## Standard error of <eta_r> against strain simulated (rate 5, kT = 1, dt_auto)\n\n")
        md.write("| strain averaged | <eta_r> | standard error |\n|---|---|---|\n")
        for srow in stat:
            md.write("| {:.3g} | {:.5g} | {:.3g} |\n".format(*srow))
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(1, 3, figsize=(15, 4.5))
        for integ in INTEGRATORS:
            for rate in rates:
                sel = [r for r in rows if r[0] == integ and r[1] == rate and r[8] == "ok" and r[2] != FACTORS[-1]]
                if not sel:
                    continue
                w = [r[4] for r in sel]
                ax[0].loglog(w, [max(r[5], 1e-12) for r in sel], "o-", label=f"{integ}, rate {rate:g}")
                ax[1].loglog(w, [max(r[6], 1e-16) for r in sel], "o-", label=f"{integ}, rate {rate:g}")
        ax[0].set(xlabel="wall time (s)", ylabel="|<eta_r> - <eta_r>_finest|", title="viscosity")
        ax[1].set(xlabel="wall time (s)", ylabel="RMS position error (d)", title="trajectory after 0.1 strain")
        if stat:
            ax[2].loglog([s[0] for s in stat], [s[2] for s in stat], "o-")
        ax[2].set(xlabel="strain averaged", ylabel="standard error of <eta_r>", title="statistics (rate 5, kT = 1)")
        for x in ax[:2]:
            x.legend()
        fig.tight_layout()
        fig.savefig(os.path.join(a.out, "work_precision.png"), dpi=110)
    except ImportError:
        print("matplotlib missing: no plot", file=sys.stderr)
    print(open(os.path.join(a.out, "results.md")).read())


if __name__ == "__main__":
    main()
