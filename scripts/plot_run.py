#!/usr/bin/python3
"""Plots a thicken run: eta_r and the stress terms against strain, and R_k for each k over
sigma_xz / <sigma_xz> (the paper's Fig. 2 layout).

    /usr/bin/python3 scripts/plot_run.py quick.h5 [-o quick.png]
"""
import argparse
import sys

import h5py
import numpy as np


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("file")
    ap.add_argument("-o", "--output")
    a = ap.parse_args()
    try:
        f = h5py.File(a.file, "r")
        ts = f["timeseries"]
        strain, eta = ts["strain"][:], ts["eta_r"][:]
    except (OSError, KeyError) as e:
        sys.exit(f"{a.file}: not a thicken output with /timeseries ({e})")
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    ks = sorted((g for g in f.get("analysis", {}) if g.startswith("k") and g[1:].isdigit()), key=lambda g: int(g[1:]))
    fig, ax = plt.subplots(2, 1, figsize=(9, 7), sharex=True)
    ax[0].plot(strain, eta, "k-", lw=1.2, label="total")
    pars = f["parameters"].attrs
    scale = 1.0 / (float(pars["drag.eta0"]) * float(pars["flow.rate"]))  # sigma_xz -> eta_r units
    for name in ("contact", "friction", "lubrication", "brownian", "kinetic"):
        if f"stress_{name}" in ts:
            ax[0].plot(strain, ts[f"stress_{name}"][:, 4] * scale, lw=0.8, label=name)
    ax[0].set_ylabel("eta_r (sigma_xz / eta0 rate)")
    ax[0].legend(fontsize=8, ncol=3)
    smin = float(f["summary"].attrs.get("strain_min", 0.0))
    late = strain > smin
    sxz = ts["stress"][:, 4]
    mean = sxz[late].mean() if late.any() else sxz.mean()
    ax[1].plot(strain, sxz / mean, "k-", lw=1, label="sigma_xz / <sigma_xz>")
    if ks:
        a_strain = f["analysis/strain"][:]
        for n, k in enumerate(ks):
            r = f[f"analysis/{k}/percolating"][:].astype(float)
            ax[1].step(a_strain, r * 0.9 + 1.2 + 1.1 * n, where="post", lw=1, label=f"R_{k[1:]} (offset)")
    ax[1].set_xlabel("strain")
    ax[1].legend(fontsize=8, ncol=3)
    title = f"{a.file}: eta_r over strain > {smin:g}: {f['summary'].attrs.get('eta_r_mean', np.nan):.4g} +- " \
            f"{f['summary'].attrs.get('eta_r_error', np.nan):.2g}"
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    out = a.output or a.file.rsplit(".", 1)[0] + ".png"
    fig.savefig(out, dpi=110)
    print(out)


if __name__ == "__main__":
    main()
