#!/usr/bin/env python3
"""The flow-curve table and figure of validation/flow_curve.sh, from the runs it left in OUT.

  /usr/bin/python3 validation/flow_curve/table.py OUT [--png OUT/flow_curve.png] [--thicken BUILD/thicken]

For each rate and engine: eta_r +- error, contacts per particle and R_4 +- error (slab criterion),
every number from `thicken summary --json` (the executable: --thicken, else $BUILD/thicken, else the
source tree's build/thicken, as flow_curve.sh finds it), which reads each file's /summary and
/analysis: thicken: OUT/thicken-<variant>-r<rate>.h5, its run's own averages over strain >
run.strain_min; LAMMPS: OUT/lammps-<newton>-r<rate>.h5, `thicken analyze` of its dump with
--stress-log of its log, so that both engines' eta_r errors come from thicken run's estimator
(analysis/mean_error.hpp). More noise seeds of a thicken point, OUT/thicken-<variant>-r<rate>-s<seed>.h5
(flow_curve.sh's SEEDS), are given to one `thicken summary` together, which combines them as the
sweeps do (analysis/repeats.hpp). The last columns compare each thicken variant with the peer it
emulates (LAMMPS newton off; newton on for peer-newton-on): the difference over the combined
standard error. This script only formats the table and draws the figure.
"""
import argparse
import glob
import json
import math
import os
import re
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def summary(thicken, paths):
    """`thicken summary --json` of the runs of one point: (eta, err, contacts, R4, R4err), strain_min."""
    done = subprocess.run([thicken, "summary", "--json", *paths], capture_output=True, text=True)
    if done.returncode != 0:
        raise RuntimeError(done.stderr.strip() or f"thicken summary exit {done.returncode}")
    s = json.loads(done.stdout)
    c = s["combined"]
    nan = float("nan")
    row = tuple(nan if c.get(k) is None else float(c[k])
                for k in ("eta_r", "eta_r_error", "mean_contacts", "R_4", "R_4_error"))
    return row, s["runs"][0]["strain_min"]


def label(engine, variant):
    if engine == "lammps":
        return f"LAMMPS peer (newton {variant})"
    return {"model": "thicken, model.md", "peer": "thicken, validation switches",
            "peer-newton-on": "thicken, switches but boundary noise"}.get(variant, f"thicken ({variant})")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("out")
    ap.add_argument("--png", default=None)
    ap.add_argument("--thicken", default=os.path.join(os.environ.get("BUILD", os.path.join(ROOT, "build")), "thicken"))
    o = ap.parse_args()
    if not os.path.isdir(o.out):
        sys.exit(f"table.py: {o.out}: no such folder")
    if not os.access(o.thicken, os.X_OK):
        sys.exit(f"table.py: {o.thicken}: no thicken executable (build first, or --thicken / BUILD)")
    files = {}  # (engine, variant) -> rate -> [paths, one per noise seed]
    for path in sorted(glob.glob(os.path.join(o.out, "*-r*.h5"))):
        m = re.match(r"(thicken|lammps)-(.+)-r([0-9.]+)(?:-s[0-9]+)?\.h5$", os.path.basename(path))
        if m:
            files.setdefault((m.group(1), m.group(2)), {}).setdefault(float(m.group(3)), []).append(path)
    rows, seeds, strain_min = {}, {}, set()
    for k, by_rate in files.items():
        for r, paths in by_rate.items():
            try:
                row, smin = summary(o.thicken, paths)
            except (OSError, RuntimeError, ValueError, KeyError) as e:
                print(f"# skipped {' '.join(paths)}: {e}", file=sys.stderr)
                continue
            rows.setdefault(k, {})[r] = row
            seeds.setdefault(k, {})[r] = len(paths)
            if smin is not None:
                strain_min.add(smin)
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
        ax.set_title(f"N = 1688, phi = 0.56, averages over strain > {', '.join(f'{x:g}' for x in sorted(strain_min))}")
        ax.legend(fontsize=8)
        fig.tight_layout()
        fig.savefig(o.png, dpi=120)
        print(f"# figure: {o.png}", file=sys.stderr)


if __name__ == "__main__":
    main()
