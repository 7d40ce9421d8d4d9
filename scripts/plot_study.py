#!/usr/bin/python3
"""The paper's figures from a sweep (docs/sweeps.md): `thicken plot FOLDER` runs this.

    /usr/bin/python3 scripts/plot_study.py FOLDER [--k 4] [--point NAME] [--pdf] [-o OUTDIR]

FOLDER is a sweep's output folder (summary.h5 and the points' files). Writes into OUTDIR (default
FOLDER/figures):
  fig1a_flow_curve      eta_r(rate) with error bars, one curve per size (and per value of any other
                        key the sweep varies); the seeds of a point as one, from the table's
                        /combined (thicken sweep combines them: weighted mean, error at least
                        their spread)
  fig1b_stress_strain   sigma_xz / rate against strain, several rates (the largest size)
  fig2_rk_strain        R_k against strain for every k, over sigma_xz/<sigma_xz> (one point: --point,
                        default the rate nearest the critical one, else the middle rate)
  fig3_R                R_k against rate per size, and its collapse (with fss-k<K>.json of `thicken fss`)
  fig4_P_S_Smax         P, S, S_max against rate per size, and their collapses (same); both combined
                        over seeds as fig1a
  figS1_eta_sigma       the paper's SI Fig. S1: eta_r against sigma_xz, one series per (eta0, k0)
                        and size, R_k below
  figS2_eta_X           the paper's SI Fig. S2: eta_r against X = (sigma_xz / eta0) sqrt(m / k),
                        k = k0 rate, the same series, R_k below
  fig_contact_energy    the same against E_c / kT = (sigma_xz d^2)^2 / (2 k kT), the energy of a
                        contact loaded by the stress over kT (docs/science.md)
  spectrum              the sigma_xz power spectrum of every rate (the largest size)
  fig5_network          one frame's k-neighbour contact network, coloured by the local |sigma_xz|
                        (--frame-point NAME, default the highest rate of the largest size whose
                        file has a trajectory; skipped when none has). The frame is exported with
                        `thicken export ovito` into fig5_frame.dump and fig5_frame.bonds.dump, which
                        OVITO opens too.
Each figure has a caption line: the data's source, N, the rates and the averaging window.
Prints one line per figure written. Exit 2 when FOLDER holds no sweep summary (or one without
/combined, from an older thicken: `thicken sweep SWEEP.toml --summary` rewrites it); a point whose
file cannot be read (truncated, damaged) is named on stderr and left out of every figure, the other
seeds of its state point with it.
"""
import argparse
import json
import os
import sys

import h5py
import numpy as np


def load_table(folder, group="points"):
    path = os.path.join(folder, "summary.h5")
    if not os.path.isfile(path):
        print(f"thicken plot: {path}: not found: not a sweep folder (thicken sweep writes summary.h5)", file=sys.stderr)
        sys.exit(2)
    try:
        f = h5py.File(path, "r")
        g = f[group]
    except (OSError, KeyError) as e:
        hint = (" (written by an older thicken: thicken sweep SWEEP.toml --summary rewrites it)"
                if group == "combined" else "")
        print(f"thicken plot: {path}: not a sweep summary ({e}){hint}", file=sys.stderr)
        sys.exit(2)
    names = "name" if group == "points" else "points"
    try:
        t = {k: g[k][:] for k in g}
        t[names] = np.array(g.attrs[names].split("\n") if g.attrs[names] else [], dtype=str)  # "": no rows
        if group == "points":
            t["status"] = np.array(g.attrs["status"].split("\n"))
    except (OSError, KeyError, ValueError) as e:
        print(f"thicken plot: {path}: /{group}: not a readable sweep summary ({e})", file=sys.stderr)
        sys.exit(2)
    for k, v in t.items():
        if len(v) != len(t[names]):
            print(f"thicken plot: {path}: /{group}/{k}: {len(v)} values for {len(t[names])} rows", file=sys.stderr)
            sys.exit(2)
    t["grid_keys"] = str(g.attrs.get("grid_keys", "")).split()
    return t


def readable(folder, name):
    """Why the point's file cannot be drawn from (truncated, damaged), or None: what the figures read
    of it, read once here, so that one bad file is named and left out instead of ending the plot."""
    path = os.path.join(folder, f"{name}.h5")
    try:
        with h5py.File(path, "r") as f:
            ts = f["timeseries"]
            ts["strain"][:], ts["stress"][:, 4]
            dict(f["summary"].attrs), dict(f["parameters"].attrs)
            if "analysis" in f:
                for g in f["analysis"]:
                    if g.startswith("k") and g[1:].isdigit():
                        f["analysis"][g]["percolating"][:]
                f["analysis/strain"][:]
            if "spectrum" in f:
                f["spectrum/frequency"][:], f["spectrum/psd_sxz"][:]
    except Exception as e:  # h5py raises OSError, KeyError, ValueError, ... for a damaged file
        return f"{path}: {type(e).__name__}: {e}"
    return None


def leave_out_unreadable(folder, t):
    """Points whose file cannot be read are named on stderr and drawn as not finished."""
    for i in np.flatnonzero(t["status"] == "ok"):
        why = readable(folder, t["name"][i])
        if why:
            print(f"thicken plot: warning: point {t['name'][i]}: cannot be read, left out of every figure, the other "
                  f"seeds of its state point with it ({why})", file=sys.stderr)
            t["status"][i] = "unreadable"


def seed_curves(c, rate_key, unreadable):
    """The combined table's rows (the seeds of a point as one) as curves against the rate: one per
    size and per value of every other key the sweep varies, each (L, label, rows in rate order).
    Rows without a finished seed, or with a seed whose file cannot be read, are left out."""
    use = c["seeds"] > 0
    for j, members in enumerate(c["points"]):
        if unreadable & set(members.split()):
            use[j] = False
    others = [k for k in c["grid_keys"] if k not in (rate_key, "system.N")]
    keys = sorted({(c["L"][j] if "L" in c else None, tuple(c[k][j] for k in others)) for j in np.flatnonzero(use)},
                  key=lambda x: (x[0] is None, x[0] or 0, x[1]))
    for L, rest in keys:
        sel = use.copy()
        if L is not None:
            sel &= c["L"] == L
        for k, v in zip(others, rest):
            sel &= c[k] == v
        order = np.argsort(c[rate_key][sel])
        text = ", ".join(f"{k.split('.')[-1]} {v:g}" for k, v in zip(others, rest))
        yield L, text, np.flatnonzero(sel)[order]


def curve(c, idx, rate_key, col):
    """Rates, values and errors of a series' rows (no error column: errors 0)."""
    e = c[col + "_error"][idx] if col + "_error" in c else np.zeros(len(idx))
    return c[rate_key][idx], c[col][idx], e


def by_size(t, rate_key):
    ok = t["status"] == "ok"
    sizes = sorted(set(t["L"][ok])) if "L" in t else [None]
    for L in sizes:
        sel = ok & (t["L"] == L) if L is not None else ok
        order = np.argsort(t[rate_key][sel])
        yield L, np.flatnonzero(sel)[order]


class OneLineParser(argparse.ArgumentParser):
    """A bad option is one line and exit 2, as every thicken command refuses bad input (not argparse's usage)."""

    def error(self, message):
        print(f"thicken plot: {message} (thicken plot FOLDER [--k K] [--rate-key KEY] [--point NAME] "
              "[--frame-point NAME] [--pdf] [-o OUTDIR])", file=sys.stderr)
        sys.exit(2)


def main():
    ap = OneLineParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("folder")
    ap.add_argument("--k", type=int, default=4)
    ap.add_argument("--rate-key", default="flow.rate")
    ap.add_argument("--point", help="the point of Fig. 2 (its name in the folder)")
    ap.add_argument("--frame-point", help="the point of Fig. 5 (its name in the folder)")
    ap.add_argument("--pdf", action="store_true", help="also PDF")
    ap.add_argument("-o", "--outdir")
    a = ap.parse_args()
    if a.outdir is not None and not a.outdir:
        print("thicken plot: -o '': an empty folder name (give the folder for the figures)", file=sys.stderr)
        sys.exit(2)
    t = load_table(a.folder)
    t["status"] = t["status"].astype(object)  # room for "unreadable"
    leave_out_unreadable(a.folder, t)
    for col, option in ((a.rate_key, "--rate-key"), (f"R_{a.k}", "--k")):
        if col not in t:
            print(f"thicken plot: {option}: {a.folder}/summary.h5: no column {col}", file=sys.stderr)
            sys.exit(2)
    groups = list(by_size(t, a.rate_key))
    largest = groups[-1][1] if groups else []
    c = load_table(a.folder, "combined")
    curves = list(seed_curves(c, a.rate_key, {n for n, st in zip(t["name"], t["status"]) if st == "unreadable"}))
    # The points asked for, before any figure is written.
    finished = {t["name"][i] for i in np.flatnonzero(t["status"] == "ok")}
    for option, name, among in (("--point", a.point, {t["name"][i] for i in largest}), ("--frame-point", a.frame_point, finished)):
        if name and name not in among:
            print(f"thicken plot: {option} {name}: no finished point of that name"
                  + (" in the largest size" if option == "--point" and name in finished else ""), file=sys.stderr)
            sys.exit(2)
    out = a.outdir or os.path.join(a.folder, "figures")
    try:
        os.makedirs(out, exist_ok=True)
        if not os.access(out, os.W_OK | os.X_OK):
            raise PermissionError(f"'{out}' is not writable")
    except OSError as e:
        print(f"thicken plot: -o {out}: cannot write the figures there ({e})", file=sys.stderr)
        sys.exit(2)
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fss = None
    fpath = os.path.join(a.folder, f"fss-k{a.k}.json")
    if os.path.exists(fpath):
        try:
            with open(fpath) as fh:
                fss = json.load(fh)
            float(fss["rate_c"]), float(fss["nu"])
        except (OSError, ValueError, KeyError, TypeError) as e:
            print(f"thicken plot: warning: {fpath}: not a thicken fss result ({e}): no collapses", file=sys.stderr)
            fss = None

    ok = t["status"] == "ok"
    smin = "?"
    if ok.any():
        with h5py.File(os.path.join(a.folder, f"{t['name'][np.flatnonzero(ok)[0]]}.h5"), "r") as f0:
            smin = f"{f0['summary'].attrs.get('strain_min', float('nan')):g}"
    Ns = sorted({int(n) for n in t["N"][ok]}) if "N" in t else []
    rates = sorted(set(t[a.rate_key][ok]))
    caption = (f"data: {os.path.normpath(a.folder)}/summary.h5; N = {', '.join(map(str, Ns))}; rates "
               f"{', '.join(f'{r:g}' for r in rates)}; averages over strain > {smin}"
               + (f" (up to {np.nanmax(t['strain_simulated'][ok]):.3g})" if "strain_simulated" in t and ok.any() else ""))

    def save(fig, name):
        fig.text(0.01, 0.003, caption, fontsize=5.5, ha="left", va="bottom", wrap=True)
        for ext in ("png", "pdf") if a.pdf else ("png",):
            p = os.path.join(out, f"{name}.{ext}")
            fig.savefig(p, dpi=120)
            print(p)
        plt.close(fig)

    def label(L, text=""):
        return ", ".join(p for p in (f"L = {L:.3g}" if L is not None else "all", text) if p)

    # Fig. 1a
    fig, ax = plt.subplots(figsize=(6, 4.5))
    for L, text, idx in curves:
        r, v, e = curve(c, idx, a.rate_key, "eta_r")
        ax.errorbar(r, v, yerr=e, marker="o", capsize=3, label=label(L, text))
    ax.set_xscale("log"), ax.set_yscale("log")
    ax.set_xlabel("shear rate"), ax.set_ylabel("eta_r (particle stress)")
    ax.legend(), ax.set_title("flow curve")
    fig.tight_layout()
    save(fig, "fig1a_flow_curve")

    def point_file(i):
        return os.path.join(a.folder, f"{t['name'][i]}.h5")

    # Fig. 1b
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for i in largest:
        with h5py.File(point_file(i), "r") as f:
            ts = f["timeseries"]
            ax.plot(ts["strain"][:], ts["stress"][:, 4] / t[a.rate_key][i], lw=0.7, label=f"rate {t[a.rate_key][i]:g}")
    ax.set_yscale("log"), ax.set_xlabel("strain"), ax.set_ylabel("sigma_xz / rate")
    ax.legend(fontsize=7), fig.tight_layout()
    save(fig, "fig1b_stress_strain")

    # Fig. 2: one point
    if len(largest):
        rates = t[a.rate_key][largest]
        if a.point:
            pick = [i for i in largest if t["name"][i] == a.point]
            if not pick:
                print(f"thicken plot: --point {a.point}: no finished point of that name", file=sys.stderr)
                sys.exit(2)
            i = pick[0]
        else:
            target = fss["rate_c"] if fss else np.median(rates)
            i = largest[int(np.argmin(np.abs(rates - target)))]
        with h5py.File(point_file(i), "r") as f:
            ts, an = f["timeseries"], f["analysis"]
            ks = sorted((g for g in an if g.startswith("k") and g[1:].isdigit()), key=lambda g: int(g[1:]))
            fig, axs = plt.subplots(len(ks) + 1, 1, figsize=(7, 1.3 * (len(ks) + 1) + 1), sharex=True)
            sxz = ts["stress"][:, 4]
            axs[0].plot(ts["strain"][:], sxz / np.mean(sxz), lw=0.7, color="k")
            axs[0].set_ylabel("sigma/<sigma>")
            axs[0].set_title(f"{t['name'][i]}")
            for ax, k in zip(axs[1:], ks):
                ax.step(an["strain"][:], an[k]["percolating"][:], where="post", lw=0.8)
                ax.set_ylabel(f"R_{k[1:]}"), ax.set_ylim(-0.1, 1.1)
            axs[-1].set_xlabel("strain")
            fig.tight_layout()
            save(fig, "fig2_rk_strain")

    def collapse_panel(ax, col, a_exp, ylabel):
        for L, text, idx in curves:
            r, v, e = curve(c, idx, a.rate_key, col)
            x = (r - fss["rate_c"]) * L ** (1 / fss["nu"])
            ax.errorbar(x, v * L ** (-a_exp), yerr=e * L ** (-a_exp), marker="o", ls="", capsize=2,
                        label=label(L, text))
        ax.set_xlabel("(rate - rate_c) L^(1/nu)"), ax.set_ylabel(ylabel)

    # Fig. 3
    col = f"R_{a.k}"
    ncol = 2 if fss else 1
    fig, axs = plt.subplots(1, ncol, figsize=(5.5 * ncol, 4.2), squeeze=False)
    for L, text, idx in curves:
        r, v, e = curve(c, idx, a.rate_key, col)
        axs[0, 0].errorbar(r, v, yerr=e, marker="o", capsize=2, label=label(L, text))
    axs[0, 0].set_xlabel("shear rate"), axs[0, 0].set_ylabel(col), axs[0, 0].legend()
    if fss:
        collapse_panel(axs[0, 1], col, 0.0, col)
        axs[0, 1].set_title(f"rate_c {fss['rate_c']:.3g}, nu {fss['nu']:.3g}")
    fig.tight_layout()
    save(fig, "fig3_R")

    # Fig. 4
    quantities = [(f"P_{a.k}", "a_P_"), (f"S_{a.k}", "a_S_"), (f"S_max_{a.k}", "a_S_max_")]
    fig, axs = plt.subplots(ncol, 3, figsize=(14, 4 * ncol), squeeze=False)
    for n, (q, key) in enumerate(quantities):
        if q not in c:
            continue
        for L, text, idx in curves:
            r, v, e = curve(c, idx, a.rate_key, q)
            axs[0, n].errorbar(r, v, yerr=e, marker="o", capsize=2, label=label(L, text))
        axs[0, n].set_xlabel("shear rate"), axs[0, n].set_ylabel(q)
        if fss:
            collapse_panel(axs[1, n], q, fss[key], f"{q} L^(-{fss[key]:.3g})")
    axs[0, 0].legend()
    fig.tight_layout()
    save(fig, "fig4_P_S_Smax")

    # The paper's SI Figs. S1 and S2: eta_r against sigma_xz, and against the paper's
    # X = (sigma_xz / eta0) sqrt(m / k), k = k0 rate, one series per (eta0, k0) (and size), with R_k
    # below each. Points that differ only in eta0 and k0 fall on one curve of S2 if the contact time
    # sqrt(m/k) against the viscous time eta0/sigma is what sets the state (docs/science.md).
    timescale_figures(a, t, ok, point_file, save, plt)

    # sigma_xz spectra
    fig, ax = plt.subplots(figsize=(6, 4.5))
    for i in largest:
        with h5py.File(point_file(i), "r") as f:
            if "spectrum" in f:
                ax.loglog(f["spectrum/frequency"][1:], f["spectrum/psd_sxz"][1:], lw=0.8, label=f"rate {t[a.rate_key][i]:g}")
    ax.set_xlabel("frequency (per unit strain)"), ax.set_ylabel("PSD of sigma_xz"), ax.legend(fontsize=7)
    fig.tight_layout()
    save(fig, "spectrum")

    fig5(a, t, ok, largest, point_file, out, save, plt)


def series_parameters(t, i, point_file):
    """(eta0, k0, kT) of point i: its summary columns where the sweep varies them, else its file's scene."""
    keys = ("drag.eta0", "contact.k0", "thermal.kT")
    if all(k in t for k in keys):
        return tuple(float(t[k][i]) for k in keys)
    with h5py.File(point_file(i), "r") as f:
        p = f["parameters"].attrs
        return tuple(float(t[k][i]) if k in t else float(p[k]) for k in keys)


def timescale_figures(a, t, ok, point_file, save, plt):
    col = f"R_{a.k}"
    series = {}
    for i in np.flatnonzero(ok):
        eta0, k0, kT = series_parameters(t, i, point_file)
        rate = t[a.rate_key][i]
        s, se = t["sigma_xz"][i], t["sigma_xz_error"][i]
        scale = np.sqrt(1.0 / (k0 * rate)) / eta0
        # the energy of a contact loaded by sigma d^2, over kT: (sigma d^2)^2 / (2 k kT)
        energy = s * s / (2 * k0 * rate * kT) if kT > 0 else np.nan
        n = int(t["N"][i]) if "N" in t else 0
        series.setdefault((eta0, k0, n), []).append(
            (s, se, s * scale, se * scale, t["eta_r"][i], t["eta_r_error"][i], t[col][i], t[col + "_error"][i],
             energy, 2 * energy * se / s if s else np.nan))
    sizes = sorted({key[2] for key in series})
    markers = dict(zip(sizes, "os^D"))
    for name, xi, xlabel in (("figS1_eta_sigma", 0, "sigma_xz (kT / d^3)"),
                             ("figS2_eta_X", 2, "X = (sigma_xz / eta0) sqrt(m / k)"),
                             ("fig_contact_energy", 8, "E_c / kT = (sigma_xz d^2)^2 / (2 k kT)")):
        fig, axs = plt.subplots(2, 1, figsize=(6.5, 7), sharex=True, gridspec_kw={"height_ratios": [2, 1]})
        for c, ((eta0, k0, n), pts) in enumerate(sorted(series.items())):
            p = np.array(sorted(pts))
            colour = f"C{sorted({(e, k) for e, k, _ in series}).index((eta0, k0)) % 10}"
            lab = f"eta0 {eta0:g}, k0 {k0:g}" + (f", N {n}" if len(sizes) > 1 else "")
            mk = markers.get(n, "o")
            axs[0].errorbar(p[:, xi], p[:, 4], xerr=p[:, xi + 1], yerr=p[:, 5], marker=mk, color=colour,
                            ls="-" if n == sizes[0] else ":", capsize=2, ms=4, label=lab)
            axs[1].errorbar(p[:, xi], p[:, 6], xerr=p[:, xi + 1], yerr=p[:, 7], marker=mk, color=colour,
                            ls="-" if n == sizes[0] else ":", capsize=2, ms=4)
        axs[0].set_xscale("log"), axs[0].set_yscale("log")
        axs[0].set_ylabel("eta_r (particle stress / (eta0 rate))"), axs[0].legend(fontsize=6)
        axs[1].set_ylabel(col), axs[1].set_ylim(-0.05, 1.05), axs[1].set_xlabel(xlabel)
        if xi >= 2:
            for ax in axs:
                ax.axvline(1.0, color="0.6", lw=0.8, ls="--")
        axs[0].set_title("eta_r against " + {0: "the stress (SI Fig. S1)", 2: "the paper's X (SI Fig. S2)",
                                             8: "the contact's energy over kT"}[xi])
        fig.tight_layout(rect=(0, 0.03, 1, 1))
        save(fig, name)


def read_dump_items(path, item):
    """Column names and rows of the `ITEM: <item> ...` section of a one-frame LAMMPS dump."""
    with open(path) as fh:
        lines = fh.read().splitlines()
    for k, line in enumerate(lines):
        if line.startswith("ITEM: " + item):
            names = line[len("ITEM: " + item):].split()
            rows = np.loadtxt(lines[k + 1:], ndmin=2)
            return {n: rows[:, c] for c, n in enumerate(names)}
    raise ValueError(f"{path}: no ITEM: {item}")


def fig5(a, t, ok, largest, point_file, out, save, plt):
    """The paper's Fig. 5: the k-neighbour network of one frame, coloured by the local |sigma_xz|."""
    import subprocess

    def has_trajectory(i):
        with h5py.File(point_file(i), "r") as f:
            return "particles/all/position/value" in f

    if a.frame_point:
        pick = [i for i in np.flatnonzero(ok) if t["name"][i] == a.frame_point]
    else:
        pick = sorted((i for i in largest if ok[i] and has_trajectory(i)), key=lambda i: t[a.rate_key][i])[-1:]
    if not pick or not has_trajectory(pick[0]):
        print("fig5_network: skipped: no finished point with a trajectory (output.trajectory_every > 0"
              + (f"; --frame-point {a.frame_point}" if a.frame_point else "") + ")", file=sys.stderr)
        return
    i = pick[0]
    exe = os.environ.get("THICKEN_EXE", "thicken")
    prefix = os.path.join(out, "fig5_frame")
    done = subprocess.run([exe, "export", "ovito", point_file(i), "--frame", "-1", "--k", str(a.k), "-o", prefix],
                          stdout=subprocess.DEVNULL)
    if done.returncode != 0:  # thicken said why on stderr
        print(f"fig5_network: skipped: thicken export ovito of {t['name'][i]} failed (exit {done.returncode})",
              file=sys.stderr)
        return
    atoms = read_dump_items(prefix + ".dump", "ATOMS")
    bonds = read_dump_items(prefix + ".bonds.dump", "ENTRIES")
    member = atoms["type"] == 2
    pos = np.stack([atoms["x"], atoms["y"], atoms["z"]], axis=1)
    local = np.abs(atoms["sigma_xz_local"])
    fig = plt.figure(figsize=(7, 6))
    ax = fig.add_subplot(projection="3d")
    ax.scatter(*pos[~member].T, s=1, c="0.8", depthshade=False)
    from matplotlib.colors import LogNorm
    vals = local[member]
    positive = vals[vals > 0]
    norm = LogNorm(vmin=max(positive.min(), positive.max() * 1e-3), vmax=positive.max()) if positive.size else None
    sc = ax.scatter(*pos[member].T, s=14, c=np.maximum(vals, norm.vmin if norm else 0), cmap="inferno", norm=norm,
                    depthshade=False)
    # The k-network's bonds inside the box (those across a periodic face are left out of the drawing).
    kb = bonds["k_bond"] == 1
    i1, i2 = bonds["batom1"][kb].astype(int) - 1, bonds["batom2"][kb].astype(int) - 1
    close = np.linalg.norm(pos[i1] - pos[i2], axis=1) < 1.01
    for p, q in zip(pos[i1[close]], pos[i2[close]]):
        ax.plot(*np.stack([p, q]).T, color="0.3", lw=0.4)
    fig.colorbar(sc, ax=ax, shrink=0.6, label="|sigma_xz| per particle volume")
    ax.set_xlabel("x (flow)"), ax.set_ylabel("y (vorticity)"), ax.set_zlabel("z (gradient)")
    perc = "percolating" if atoms["percolating"][member].max(initial=0) > 0 else "not percolating"
    with h5py.File(point_file(i), "r") as f:
        strain = f["observables/strain/value"][-1]
    ax.set_title(f"{t['name'][i]}: {a.k}-neighbour network at strain {strain:.3g} "
                 f"({member.sum()} of {len(member)} particles, {perc})", fontsize=8)
    fig.tight_layout()
    save(fig, "fig5_network")


if __name__ == "__main__":
    main()
