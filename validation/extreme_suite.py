#!/usr/bin/python3
"""The longer stiff and extreme scene suite (issue 5, section 3).

Runs a longer version of each case of tests/apps/test_extreme_scenes.cpp from one base scene
(validation/extreme/base.toml: N = 1000, phi = 0.5, rate 5, k0 = 1e7, mu = 1, kT = 1, lubrication on) with
the overrides of the CASES table below, and checks that each case either

  * ran stably: exit 0, status "completed", no NaN or Inf in any stored time series, every stored
    stress finite, max overlap below the case's bound (the paper's 3 % where the scene keeps the
    paper's stiff contacts, else the blow-up guard's 0.25 d), kinetic temperature finite; or
  * stopped cleanly: exit 3 and an output file that h5py opens, with /summary/status present;
    accepted only for the cases marked may_stop (near random close packing), a failure for the
    others, which the engine is built to run.

Anything else fails (exit 2 too, except with --integrator implicit/overdamped, where the binary may
not have the scheme yet: an exit 2 whose message names the integrator is reported as 'not
available'; an exit 2 for any other reason still fails).

    /usr/bin/python3 validation/extreme_suite.py                 # full: about 5 minutes on 2 cores
    /usr/bin/python3 validation/extreme_suite.py --quick         # N = 400 and short runs: 10-20 s
    /usr/bin/python3 validation/extreme_suite.py --integrator implicit --out /tmp/implicit.md

Writes a markdown table (default validation/extreme/results.md; --quick defaults to
validation/extreme/results-quick.md), prints one line per case, and exits 1 if any case fails.
Run outputs (HDF5, stdout/stderr of each run) go to --workdir (default /tmp/thicken-extreme-suite),
with a private copy of the binary (a rebuild during the suite does not mix binaries). Runs get
OMP_WAIT_POLICY=passive unless --omp-wait-policy says otherwise: on a shared 2-core machine, one
busy core makes libgomp's default spinning 5-50x slower, and the results are the same bit for bit.
"""
import argparse
import datetime
import math
import os
import hashlib
import random
import resource
import shutil
import socket
import subprocess
import sys
import time

import h5py
import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BASE_SCENE = os.path.join(ROOT, "validation", "extreme", "base.toml")
OVERLAP_FILE = "@OVERLAP_FILE@"  # replaced by the data file written into the work directory
MAX_OVERLAP = 0.25  # d: the blow-up guard (docs/numerics.md)
PAPER_OVERLAP = 0.03  # d: the paper's "overlaps observed < 3 %" (model.md §0)

# Every case in one place: name, what it tests, its --set overrides (table.key=value, read as TOML by
# thicken) and its run length (strain; time in tau0 when flow.rate = 0) in the full and the --quick
# suite. Optional: "samples" (time-series samples per run, default 200) and "snapshots" (analysed
# snapshots per run, default 10), "bound" (the largest overlap in d a completed run may reach; default
# the paper's 3 %, held where the scene keeps the paper's stiff contacts) and "may_stop" (exit 3 is a
# pass; default False: the case must run). Sampling intervals and run.strain_min (= length / 4)
# follow from the length. The short test suite runs N = 400 for strain 0.02 (less for the stiff ones).
CASES = [
    dict(name="soft_k0_1e5", what="contact.k0 = 1e5 (k = 5e5)",
         sets=["contact.k0=1e5"], full=4.0, quick=0.2, bound=MAX_OVERLAP),
    dict(name="stiff_k0_1e9", what="contact.k0 = 1e9 (k = 5e9, dt 10x smaller)",
         sets=["contact.k0=1e9"], full=0.3, quick=0.01),
    dict(name="slow_rate_1e-3", what="flow.rate = 1e-3 (Peclet ~ 1e-2, k = 1e4)",
         sets=["flow.rate=1e-3"], full=2e-3, quick=5e-5, bound=MAX_OVERLAP),
    dict(name="fast_rate_1e3", what="flow.rate = 1e3 (k = 1e10)",
         sets=["flow.rate=1e3"], full=10.0, quick=0.5, bound=MAX_OVERLAP),
    dict(name="dilute_phi_0.05", what="system.phi = 0.05",
         sets=["system.phi=0.05"], full=4.0, quick=0.1),
    dict(name="dense_phi_0.62", what="system.phi = 0.62 (near random close packing)",
         sets=["system.phi=0.62"], full=1.5, quick=0.05, bound=MAX_OVERLAP, may_stop=True),
    dict(name="thin_eta0_0.01", what="drag.eta0 = 0.01 (inertia dominated)",
         sets=["drag.eta0=0.01"], full=2.0, quick=0.1),
    dict(name="thick_eta0_100", what="drag.eta0 = 100 (dt capped by the squeeze dashpot)",
         sets=["drag.eta0=100"], full=0.08, quick=0.002),
    dict(name="athermal_kT_0", what="thermal.kT = 0 (no noise)",
         sets=["thermal.kT=0"], full=2.0, quick=0.1),
    dict(name="pure_brownian_rate_0", what="flow.rate = 0, contact.k = 5e4 (length is time)",
         sets=["flow.rate=0", "contact.k=5e4"], full=2.0, quick=0.05),
    dict(name="frictionless_mu_0", what="contact.mu = 0",
         sets=["contact.mu=0"], full=4.0, quick=0.1),
    dict(name="mu_10", what="contact.mu = 10",
         sets=["contact.mu=10"], full=2.0, quick=0.1),
    dict(name="two_particles_N_2", what="system.N = 2 at phi = 0.001 (L = 10.2)",
         sets=["system.N=2", "system.phi=0.001"], full=40.0, quick=0.5),
    dict(name="large_N_1e5", what="system.N = 1e5 (~500 steps full, ~100 quick)",
         sets=["system.N=1e5"], full=0.015, quick=0.003, samples=50, snapshots=3),
    dict(name="overlaps_10_percent", what="200 particles in 100 pairs overlapping by 0.1 d (box 10)",
         sets=["system.N=200", "system.phi=0.10471975511965977", 'system.init="' + OVERLAP_FILE + '"'],
         full=10.0, quick=0.2, bound=0.1005),  # no more than the start's 0.1 d
]
QUICK_SETS = ["system.N=400"]  # cases that set N themselves override this
INTEGRATORS = ["verlet", "implicit", "overdamped"]


def write_overlap_file(path):
    """200 particles in 100 pairs overlapping by 10 % of d in a box of edge 10 (as the test suite)."""
    rng = random.Random(5)
    lines = ["overlapping pairs", "", "200 atoms", "1 atom types", "", "0 10 xlo xhi", "0 10 ylo yhi",
             "0 10 zlo zhi", "", "Atoms # sphere", ""]
    i = 1
    for a in range(5):
        for b in range(5):
            for c in range(4):
                n = [rng.gauss(0, 1) for _ in range(3)]
                ln = math.sqrt(sum(x * x for x in n))
                ctr = (2.0 * a + 1.0, 2.0 * b + 1.0, 2.5 * c + 1.25)
                for side in (-0.45, 0.45):  # centres 0.9 apart: overlap 0.1 d
                    xyz = " ".join("%.12g" % (ctr[d] + side * n[d] / ln) for d in range(3))
                    lines.append("%d 1 1 1.909859 %s" % (i, xyz))  # id type diameter density(m = 1)
                    i += 1
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")


def private_binary(src, workdir, tries=10):
    """Copy the binary into the work directory (the build may be rebuilt while the suite runs) and
    check that the copy starts; retried while a rebuild is writing it."""
    dst = os.path.join(workdir, "thicken")
    for _ in range(tries):
        try:
            before = os.stat(src)
            shutil.copy2(src, dst)
            after = os.stat(src)
            if (before.st_mtime_ns == after.st_mtime_ns and before.st_size == after.st_size > 0 and
                    subprocess.run([dst, "--help"], capture_output=True).returncode == 0):
                with open(dst, "rb") as f:
                    sha = hashlib.sha1(f.read()).hexdigest()[:12]
                mtime = datetime.datetime.fromtimestamp(after.st_mtime).strftime("%Y-%m-%d %H:%M")
                return dst, sha, mtime
        except OSError:
            pass
        time.sleep(3)
    sys.exit("cannot get a working copy of %s (being rebuilt?)" % src)


def case_args(case, quick, out, integrator, overlap_file, extra=()):
    length = case["quick" if quick else "full"]
    own = [s.replace(OVERLAP_FILE, overlap_file) for s in case["sets"]]
    keys = {s.split("=", 1)[0] for s in own}
    sets = [s for s in (QUICK_SETS if quick else []) if s.split("=", 1)[0] not in keys] + own
    sets += ["run.strain=%.6g" % length, "run.strain_min=%.6g" % (length / 4),
             "output.sample_every=%.6g" % (length / case.get("samples", 200)),
             "analysis.sample_every=%.6g" % (length / case.get("snapshots", 10)),
             "integrator.type=" + integrator] + list(extra)
    args = [BASE_SCENE]
    for s in sets:
        args += ["--set", s]
    return args + ["-o", out], sets


def finite(a):
    return bool(np.all(np.isfinite(np.asarray(a, dtype=float))))


def attr(group, name, default=None):
    v = group.attrs.get(name, default)
    if isinstance(v, bytes):
        v = v.decode()
    return v


def inspect(path):
    """Everything the table needs from one output file; raises if h5py cannot open it."""
    r = {}
    with h5py.File(path, "r") as f:
        s = f["summary"] if "summary" in f else None
        r["has_status"] = s is not None and "status" in s.attrs
        r["status"] = attr(s, "status", "") if s is not None else ""
        if s is not None:
            for k in ("steps", "dt", "eta_r_mean", "eta_r_error", "eta_r_samples", "max_overlap", "N"):
                r[k] = attr(s, k)
        p = f["parameters"].attrs if "parameters" in f else {}
        rate = float(p.get("flow.rate", "nan")) if "flow.rate" in p else float("nan")
        L = float(p["system.L"]) if "system.L" in p else float("nan")
        N = float(p["system.N"]) if "system.N" in p else float(r.get("N") or "nan")
        r["rate"], r["version"] = rate, attr(f["parameters"], "git_revision", "") if "parameters" in f else ""
        ts = f["timeseries"] if "timeseries" in f else None
        n = min((ts[k].shape[0] for k in ts), default=0) if ts is not None else 0
        r["samples"] = n
        r["series_finite"] = True
        r["stress_finite"] = True
        if n:
            for k in ts:
                if k == "eta_r" and not rate > 0:
                    continue  # sigma_xz / (eta0 rate) is NaN by definition without shear
                ok = finite(ts[k][:n])
                r["series_finite"] &= ok
                if k.startswith("stress") or k == "eta_r":
                    r["stress_finite"] &= ok
            r["strain"] = float(ts["strain"][n - 1])
            r["time"] = float(ts["time"][n - 1])
            r["ts_max_overlap"] = float(np.max(ts["max_overlap"][:n]))
            if "stress_kinetic" in ts:
                k = ts["stress_kinetic"][:n]
                t = -(k[:, 0] + k[:, 1] + k[:, 2]) * L ** 3 / (3 * N)  # sum m v'^2 / (3 N), v' peculiar
                x = ts["time"][:n]
                late = x > 0.25 * x[-1]  # as run.strain_min = length / 4
                r["T_kin"] = float(np.mean(t[late] if late.any() else t))
                r["T_kin_finite"] = finite(t)
    return r


def fmt(x, spec="%.3g"):
    if x is None or (isinstance(x, float) and math.isnan(x)):
        return "-"
    return spec % x


def run_case(case, a, overlap_file):
    out = os.path.join(a.workdir, case["name"] + ".h5")
    for p in (out, out + ".ckpt"):
        if os.path.exists(p):
            os.remove(p)
    args, sets = case_args(case, a.quick, out, a.integrator, overlap_file, a.set)
    cmd = [a.binary, "run"] + args + ["--threads", str(a.threads), "--quiet"]
    t0 = time.monotonic()
    ru0 = resource.getrusage(resource.RUSAGE_CHILDREN)
    try:
        p = subprocess.run(cmd, capture_output=True, text=True, timeout=a.timeout, env=a.env)
        code, stdout, stderr = p.returncode, p.stdout, p.stderr
    except subprocess.TimeoutExpired as e:
        code, stdout, stderr = None, e.stdout or "", e.stderr or ""
        stdout, stderr = (x.decode() if isinstance(x, bytes) else x for x in (stdout, stderr))
    wall = time.monotonic() - t0
    ru1 = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (ru1.ru_utime - ru0.ru_utime) + (ru1.ru_stime - ru0.ru_stime)
    with open(os.path.join(a.workdir, case["name"] + ".log"), "w") as f:
        f.write(" ".join(cmd) + "\n--- stdout\n" + stdout + "--- stderr\n" + stderr)
    r = dict(name=case["name"], what=case["what"], sets=sets, code=code, wall=wall, cpu=cpu, note="",
             bound=case.get("bound", PAPER_OVERLAP), may_stop=case.get("may_stop", False))
    diag = next((ln.strip() for ln in stderr.splitlines() if ln.strip()), "")
    info, err = None, ""
    if os.path.exists(out):
        try:
            info = inspect(out)
        except Exception as e:  # noqa: BLE001 - any failure to read is the finding
            err = "output not readable: %s" % e
    r["info"] = info or {}
    i = r["info"]
    ovl = i.get("max_overlap")
    if ovl is None or (isinstance(ovl, float) and math.isnan(ovl)):
        ovl = i.get("ts_max_overlap")
    r["overlap"] = ovl

    # the criterion
    if code is None:
        r["verdict"], r["note"] = "FAIL", "timed out after %g s" % a.timeout
    elif code == 2 and a.integrator != "verlet" and ("integrator" in diag or a.integrator in diag):
        r["verdict"], r["note"] = "not available", diag  # the binary refuses the scheme (for this scene)
    elif code == 3:
        if not case.get("may_stop", False):
            r["verdict"], r["note"] = "FAIL", "exit 3, but this case must run; " + diag
        elif info is None:
            r["verdict"], r["note"] = "FAIL", "exit 3 but " + (err or "no output file") + "; " + diag
        elif not i["has_status"]:
            r["verdict"], r["note"] = "FAIL", "exit 3 but no /summary/status; " + diag
        else:
            r["verdict"], r["note"] = "pass (clean stop)", diag
    elif code == 0:
        problems = []
        if info is None:
            problems.append(err or "no output file")
        else:
            if i["status"] != "completed":
                problems.append("status '%s'" % i["status"])
            if not i["samples"]:
                problems.append("empty time series")
            if not i["series_finite"]:
                problems.append("NaN/Inf in the time series")
            if not i["stress_finite"]:
                problems.append("stress not finite")
            bound = case.get("bound", PAPER_OVERLAP)
            if ovl is None or not (ovl < bound):
                problems.append("max overlap %s >= %g d" % (fmt(ovl), bound))
            if "T_kin_finite" not in i:
                problems.append("no kinetic stress")
            elif not i["T_kin_finite"]:
                problems.append("kinetic temperature not finite")
        r["verdict"] = "FAIL" if problems else "pass (stable)"
        r["note"] = "; ".join(problems)
    else:
        r["verdict"], r["note"] = "FAIL", "exit %s: %s" % (code, diag)
    return r


def row(r):
    i = r["info"]
    sheared = i.get("rate", 0) and i.get("rate", 0) > 0
    if sheared and i.get("eta_r_samples"):
        eta = "%.4g ± %.2g" % (i["eta_r_mean"], i["eta_r_error"])
    else:
        eta = "-"
    reached = (fmt(i.get("strain"), "%.4g") if sheared else
               ("t = " + fmt(i.get("time"), "%.4g") if "time" in i else "-"))
    fin = "-" if not i.get("samples") else ("yes" if i["stress_finite"] and i["series_finite"] else "**no**")
    T = i.get("T_kin")
    Tf = "-" if T is None else ("%.3g" % T if i.get("T_kin_finite") else "**%s**" % T)
    code = "timeout" if r["code"] is None else str(r["code"])
    return [r["name"], code, "%.1f" % r["wall"], "%.1f" % r["cpu"], fmt(i.get("steps"), "%d"), fmt(i.get("dt"), "%.3g"),
            reached, eta, fmt(r["overlap"], "%.3g"), Tf, fin, r["verdict"], r["note"].replace("|", "\\|")]


HEAD = ["case", "exit", "wall s", "cpu s", "steps", "dt", "strain reached", "eta_r (mean ± err)", "max overlap [d]",
        "T_kin", "stress finite", "verdict", "diagnostic / note"]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--quick", action="store_true", help="N = 400 and runs about 10x shorter (10-20 s)")
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--out", default=None, help="markdown results (default validation/extreme/results.md, "
                    "or results-quick.md with --quick)")
    ap.add_argument("--integrator", default="verlet", choices=INTEGRATORS,
                    help="appends --set integrator.type=TYPE to every case")
    ap.add_argument("--binary", default=os.path.join(ROOT, "build", "thicken"))
    ap.add_argument("--workdir", default="/tmp/thicken-extreme-suite")
    ap.add_argument("--timeout", type=float, default=None, help="seconds per case (default 600, quick 120)")
    ap.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                    help="extra override appended to every case (repeatable), e.g. integrator.safety=0.1")
    ap.add_argument("--omp-wait-policy", default="passive", choices=["passive", "active", "inherit"],
                    help="OMP_WAIT_POLICY for the runs (default passive: on a shared 2-core machine a busy "
                    "core makes libgomp's spinning barriers 5-50x slower; results are bit for bit the same)")
    ap.add_argument("--only", default="", help="comma-separated case names (default: all)")
    a = ap.parse_args()
    if a.out is None:
        a.out = os.path.join(ROOT, "validation", "extreme", "results-quick.md" if a.quick else "results.md")
    if a.timeout is None:
        a.timeout = 120.0 if a.quick else 600.0
    os.makedirs(a.workdir, exist_ok=True)
    a.env = dict(os.environ)
    if a.omp_wait_policy != "inherit":
        a.env["OMP_WAIT_POLICY"] = a.omp_wait_policy.upper()
    binary, binsha, binmtime = private_binary(a.binary, a.workdir)
    a.source_binary, a.binary = a.binary, binary
    overlap_file = os.path.join(a.workdir, "overlap10.data")
    write_overlap_file(overlap_file)
    cases = CASES
    if a.only:
        want = a.only.split(",")
        cases = [c for c in CASES if c["name"] in want]
        if len(cases) != len(want):
            sys.exit("unknown case in --only; cases: " + ", ".join(c["name"] for c in CASES))

    load0 = os.getloadavg()
    t0 = time.monotonic()
    results = []
    for c in cases:
        r = run_case(c, a, overlap_file)
        results.append(r)
        print("%-22s %-18s exit=%-7s wall=%6ss steps=%-8s reached=%-10s eta_r=%-18s overlap=%-9s T_kin=%-8s %s"
              % tuple([r["name"], r["verdict"]] + [row(r)[k] for k in (1, 2, 4, 6, 7, 8, 9)]
                      + [r["note"]]), flush=True)
    total = time.monotonic() - t0
    load1 = os.getloadavg()
    failed = [r["name"] for r in results if r["verdict"] == "FAIL"]

    rev = subprocess.run(["git", "-C", ROOT, "rev-parse", "--short", "HEAD"], capture_output=True,
                         text=True).stdout.strip()
    binrev = next((r["info"].get("version") for r in results if r["info"].get("version")), "")
    lines = ["# Extreme scene suite (issue 5 §3, long version)", "",
             "Command: `/usr/bin/python3 validation/extreme_suite.py%s --threads %d --integrator %s%s`; "
             "runs with OMP_WAIT_POLICY=%s. "
             % (" --quick" if a.quick else "", a.threads, a.integrator,
                "".join(" --set " + x for x in a.set), a.env.get("OMP_WAIT_POLICY", "(unset)")),
             "Date %s, host %s, repository at %s; binary `%s` built %s, sha1 %s, copied before the first "
             "case so that a rebuild during the suite does not mix binaries (git_revision in its output: "
             "%s; the binary may be built from uncommitted changes). "
             % (datetime.datetime.now().strftime("%Y-%m-%d %H:%M"), socket.gethostname(), rev,
                os.path.relpath(a.source_binary, ROOT), binmtime, binsha, binrev or "-"),
             "Load average at start %.2f, at end %.2f (wall and cpu times, cpu = user + system of the run, "
             "are only comparable on an idle machine)."
             % (load0[0], load1[0]), "",
             "Base scene `validation/extreme/base.toml` (N = 1000, phi = 0.5, rate 5, k0 = 1e7, mu = 1, kT = 1, "
             "lubrication on, dt auto)%s; every case's overrides are in the `CASES` table of "
             "`validation/extreme_suite.py` and listed below. " % (", with N = 400 (--quick)" if a.quick else ""),
             "Pass: exit 0 with status completed, no NaN/Inf in any time series, stresses finite, "
             "max overlap below the case's bound (the paper's %g d unless the cases table says otherwise; "
             "the blow-up guard is %g d) and a finite kinetic temperature; or, for the cases that may stop, "
             "exit 3 with an output that h5py opens and a `/summary/status`. T_kin = sum m v'^2 / (3 N) from `/timeseries/stress_kinetic` "
             "(peculiar velocities), averaged over the last 3/4 of the run; eta_r from `/summary` "
             "(strain > run.strain_min = length / 4, solvent 1 not included). "
             "Strain reached is the last sample's (time for rate 0)." % (PAPER_OVERLAP, MAX_OVERLAP), "",
             "| " + " | ".join(HEAD) + " |", "|" + "---|" * len(HEAD)]
    lines += ["| " + " | ".join(row(r)) + " |" for r in results]
    lines += ["", "**%d of %d cases pass%s.** Total wall time %.0f s (%.1f min)."
              % (len(results) - len(failed), len(results),
                 "; failed: " + ", ".join(failed) if failed else "", total, total / 60), "",
              "## Cases (overrides on top of the base scene)", "",
              "| case | what | overlap bound [d] | exit 3 accepted | --set |", "|---|---|---|---|---|"]
    for r in results:
        shown = [s.replace(overlap_file, "<workdir>/overlap10.data") for s in r["sets"]]
        lines.append("| %s | %s | %g | %s | `%s` |" % (r["name"], r["what"], r["bound"], "yes" if r["may_stop"] else "no",
                                                        " ".join(shown)))
    os.makedirs(os.path.dirname(os.path.abspath(a.out)), exist_ok=True)
    with open(a.out, "w") as f:
        f.write("\n".join(lines) + "\n")
    print("total wall %.0f s; %d of %d pass; results in %s" % (total, len(results) - len(failed),
                                                              len(results), a.out))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
