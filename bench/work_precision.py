#!/usr/bin/python3
"""Error against run time for thicken's integrators (issue 5, section 1).

For rates 1, 5 and 20 (N = 1688, phi = 0.56, common start from the packing, noise off) Verlet runs
at dt = dt_auto x 4, 2, 1, 1/2, 1/4, 1/8 and the implicit integrator at x 4 .. 1/2; a low-Stokes
scene (N = 400, eta0 = 100, Verlet as the reference) adds the overdamped integrator. Per run: the wall time, the error of
<eta_r> over a strain window against one reference run per scene, and the RMS error of the particle
positions after a fixed strain against it. A second part gives the standard error of <eta_r>
against the strain simulated, for a run with noise at dt_auto and rate 5. Every mean, error and RMS
is thicken's (`thicken summary --strain-min --strain-max --reference --json`): this script runs,
reads and tabulates.

    /usr/bin/python3 bench/work_precision.py            # full: about 40 minutes on 2 cores
    /usr/bin/python3 bench/work_precision.py --quick    # smoke run: N = 400, short windows (~3 min)

Writes bench/work_precision/results.md and bench/work_precision/work_precision.png (or --out DIR).
"""
import argparse
import json
import math
import os
import subprocess
import sys

import h5py

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
LADDER = [4, 2, 1, 0.5, 0.25, 0.125]
# Per integrator the dt ladder (in units of its own dt_auto) on the paper's scenes: the implicit
# step costs several Verlet steps, so its finest rungs are left out to keep the script short.
PAPER_LADDERS = {"verlet": LADDER, "implicit": [4, 2, 1, 0.5]}
# The low-Stokes cross-check (N = 400, eta0 = 100, rate 0.5, k0 = 1e6: overlaps as in the paper,
# k / (eta0 rate a) = 2e4, and contacts nearly overdamped, m k / zeta^2 = 0.56): there the dashpot
# cap makes Verlet's dt 280 times smaller than the others', and the overdamped limit is meaningful.
STOKES_SETS = ["--set", "system.N=400", "--set", "drag.eta0=100", "--set", "flow.rate=0.5", "--set",
               "contact.k0=1e6", "--set", "run.strain=0.05", "--set", "output.sample_every=0.0005",
               "--set", "output.trajectory_every=0.025"]
STOKES_LADDERS = {"verlet": [4, 2, 1], "implicit": [4, 2, 1, 0.5], "overdamped": [4, 2, 1, 0.5]}


EXE = os.path.join(ROOT, "build", "thicken")


def thicken(args):
    return subprocess.run([EXE, "run"] + args + ["--quiet"], capture_output=True, text=True)


def summary(out, lo, hi, *extra):
    """thicken summary of one run: eta_r and its error over lo < strain <= hi (and what extra asks)."""
    cmd = [EXE, "summary", out, "--strain-min", repr(lo), "--strain-max", repr(hi), "--json", *extra]
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(" ".join(cmd) + ": " + r.stdout + r.stderr)
    return json.loads(r.stdout)["runs"][0]


def auto_dt(scene, sets):
    out = "/tmp/thicken-wp-probe.h5"
    r = thicken([scene] + sets + ["--set", "run.strain=1e-6", "-o", out])
    if r.returncode != 0:
        sys.exit("probe failed: " + r.stdout + r.stderr)
    with h5py.File(out, "r") as f:
        return float(f["summary"].attrs["dt"])


def frame_time(scene, sets):
    """Time of the first trajectory frame: output.trajectory_every (strain) over the rate."""
    out = "/tmp/thicken-wp-probe.h5"
    thicken([scene] + sets + ["--set", "run.strain=1e-6", "-o", out])
    with h5py.File(out, "r") as f:
        p = f["parameters"].attrs
        return float(p["output.trajectory_every"]) / float(p["flow.rate"])


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--out", default=os.path.join(ROOT, "bench", "work_precision"))
    ap.add_argument("--rates", default="1,5,20")
    ap.add_argument("--stat-strain", type=float, default=2.0)
    ap.add_argument("--integrators", default="verlet,implicit,overdamped")
    ap.add_argument("--no-stokes", action="store_true", help="leave out the low-Stokes cross-check scene")
    ap.add_argument("--full-ladder", action="store_true",
                    help="every integrator at all six rungs x4 .. x1/8 (the implicit finest rungs take hours at rate 1)")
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
    paper = {k: LADDER for k in PAPER_LADDERS} if a.full_ladder else PAPER_LADDERS
    stokes_ladders = {k: LADDER for k in STOKES_LADDERS} if a.full_ladder else STOKES_LADDERS
    cases = [(f"rate {rate:g}", base + ["--set", f"flow.rate={rate}"], paper, ("verlet", LADDER[-1]))
             for rate in rates]
    if not a.no_stokes:
        stokes = STOKES_SETS + (["--set", "run.strain=0.01", "--set", "output.trajectory_every=0.005"] if a.quick else [])
        # Verlet's dt_auto there is 280 times below the others': it is the reference.
        cases.append(("low Stokes", stokes, stokes_ladders, ("verlet", 1)))
    for case, sets0, ladders, (ref_integ, ref_f) in cases:
        runs = {}
        for integ, ladder in ladders.items():
            if integ not in a.integrators.split(","):
                continue
            sets = sets0 + ["--set", f"integrator.type=\"{integ}\""]
            dt0 = auto_dt(scene, sets)
            t_frame = frame_time(scene, sets)
            for f in ladder:
                # A whole number of steps to the compared frame, so every run is compared at one time.
                dt = t_frame / max(1, round(t_frame / (dt0 * f)))
                out = os.path.join("/tmp", f"thicken-wp-{integ}-{case.replace(' ', '_')}-{f}.h5")
                r = thicken([scene] + sets + ["--set", f"integrator.dt={dt!r}", "-o", out])
                runs[(integ, f)] = (dt, r.returncode, out)
                print(f"{case}: {integ} dt {dt:.3g}: exit {r.returncode}", file=sys.stderr)
        # Every integrator is measured against one reference: the finest run of the most trusted.
        ref_dt, ref_code, ref_file = runs[(ref_integ, ref_f)]
        if ref_code != 0:
            sys.exit(f"{case}: the reference run failed with exit {ref_code}")
        ref_eta = summary(ref_file, 0.0, window)["eta_r"]
        for (integ, f), (dt, code, out) in runs.items():
            if code != 0:
                rows.append((integ, case, f, dt, math.nan, math.nan, math.nan, math.nan, math.nan, "exit %d" % code))
                continue
            # Positions at the first trajectory frame, which every run of the case reaches at one time.
            s = summary(out, 0.0, window, "--reference", ref_file, "--frame", "0")
            with h5py.File(out, "r") as h:
                wall = float(h["summary"].attrs["wall_s"])
            status = "reference" if (integ, f) == (ref_integ, ref_f) else "ok"
            rows.append((integ, case, f, dt, wall, s["eta_r"], abs(s["eta_r"] - ref_eta), s["position_rms"],
                         s["eta_r_error"], status))
    # statistical side: SE of <eta_r> against strain simulated, with noise, dt_auto, rate 5
    stat_out = "/tmp/thicken-wp-stat.h5"
    r = thicken([scene] + base + ["--set", "flow.rate=5", "--set", "thermal.kT=1", "--set",
                                  f"run.strain={a.stat_strain}", "--set", "output.trajectory_every=0", "-o", stat_out])
    stat = []
    if r.returncode == 0:
        with h5py.File(stat_out, "r") as h:
            end = float(h["timeseries/strain"][-1])
        start = end * 0.25  # the first quarter is the start-up transient
        for frac in (0.25, 0.5, 0.75, 1.0):
            hi = start + frac * (end - start)
            s = summary(stat_out, start, hi)
            stat.append((hi - start, s["eta_r"], s["eta_r_error"]))

    with open(os.path.join(a.out, "results.md"), "w") as md:
        md.write(f"# Work-precision results ({'quick' if a.quick else 'full'})\n\n")
        env = f"OMP_WAIT_POLICY={os.environ['OMP_WAIT_POLICY']} " if "OMP_WAIT_POLICY" in os.environ else ""
        cmd = " ".join(["/usr/bin/python3 bench/work_precision.py"] + sys.argv[1:])
        md.write(f"Command: `{env}{cmd}`. Noise off, common "
                 "start from the packing. Paper scenes (N = 1688, phi 0.56, k0 1e7, eta0 1): errors against Verlet at "
                 f"dt_auto/8, <eta_r> over strain [0, {window}], positions after 0.1 strain. Low-Stokes scene (N = 400, "
                 "eta0 100, rate 0.5, k0 1e6): errors against Verlet at its dt_auto (280 times below the others'), <eta_r> over "
                 "strain [0, 0.05], positions after 0.025 strain. dt_auto is each integrator's own (docs/numerics.md). "
                 "stat. error = the standard error of that <eta_r> (thicken's, from tau_int), for scale.\n\n")
        md.write("| integrator | scene | dt / dt_auto | dt | wall s | <eta_r> | error <eta_r> | RMS position error (d) | stat. error | status |\n")
        md.write("|---|---|---|---|---|---|---|---|---|---|\n")
        for row in rows:
            md.write("| {} | {} | {:g} | {:.3g} | {:.3g} | {:.5g} | {:.3g} | {:.3g} | {:.3g} | {} |\n".format(*row))
        md.write("\n## Standard error of <eta_r> against strain simulated (rate 5, kT = 1, dt_auto)\n\n")
        md.write("| strain averaged | <eta_r> | standard error |\n|---|---|---|\n")
        for srow in stat:
            md.write("| {:.3g} | {:.5g} | {:.3g} |\n".format(*srow))
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        names = [c[0] for c in cases]
        fig, ax = plt.subplots(2, len(names) + 1, figsize=(4.2 * (len(names) + 1), 8), squeeze=False)
        for col, case in enumerate(names):
            for integ in ("verlet", "implicit", "overdamped"):
                sel = sorted((r for r in rows if r[0] == integ and r[1] == case and r[9] == "ok"), key=lambda r: r[4])
                if not sel:
                    continue
                w = [r[4] for r in sel]
                ax[0][col].loglog(w, [max(r[6], 1e-12) for r in sel], "o-", label=integ)
                ax[1][col].loglog(w, [max(r[7], 1e-16) for r in sel], "o-", label=integ)
            ax[0][col].set(xlabel="wall time (s)", ylabel="|<eta_r> - reference|", title=f"viscosity, {case}")
            ax[1][col].set(xlabel="wall time (s)", ylabel="RMS position error (d)", title=f"trajectory, {case}")
            ax[0][col].legend()
            ax[1][col].legend()
        if stat:
            ax[0][-1].loglog([s[0] for s in stat], [s[2] for s in stat], "o-")
        ax[0][-1].set(xlabel="strain averaged", ylabel="standard error of <eta_r>", title="statistics (rate 5, kT = 1)")
        ax[1][-1].axis("off")
        fig.tight_layout()
        fig.savefig(os.path.join(a.out, "work_precision.png"), dpi=100)
    except ImportError:
        print("matplotlib missing: no plot", file=sys.stderr)
    print(open(os.path.join(a.out, "results.md")).read())


if __name__ == "__main__":
    main()
