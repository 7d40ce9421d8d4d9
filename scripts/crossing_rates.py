#!/usr/bin/python3
"""Where R_k crosses a level in each series of a sweep: the rate at which R_k reaches LEVEL
(default 0.5), interpolated linearly in log(rate) between the two bracketing rates, per series (the
points that share every other grid and zip key).

    /usr/bin/python3 scripts/crossing_rates.py FOLDER/summary.csv [--k 4] [--level 0.5]

Prints one Markdown row per series: its keys, the bracketing rates with their R_k, and the crossing
('below the grid' or 'above the grid' when R_k stays on one side).
"""
import argparse
import csv
import math
import sys


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("summary")
    ap.add_argument("--k", type=int, default=4)
    ap.add_argument("--level", type=float, default=0.5)
    ap.add_argument("--rate-key", default="flow.rate")
    a = ap.parse_args()
    try:
        rows = [r for r in csv.DictReader(open(a.summary)) if r["status"] == "ok"]
    except OSError as e:
        print(f"crossing_rates.py: {a.summary}: {e.strerror}", file=sys.stderr)
        sys.exit(2)
    col = f"R_{a.k}"
    if not rows or col not in rows[0] or a.rate_key not in rows[0]:
        print(f"crossing_rates.py: {a.summary}: no finished point with {col} and {a.rate_key}", file=sys.stderr)
        sys.exit(2)
    fixed = ("point", "status", "stopped_on")
    keys = [k for k in rows[0] if k != a.rate_key and k not in fixed and "." in k]
    series = {}
    for r in rows:
        series.setdefault(tuple(r[k] for k in keys), []).append((float(r[a.rate_key]), float(r[col])))
    print("| " + " | ".join(keys) + f" | bracket ({col}) | rate at {col} = {a.level:g} |")
    print("|" + " --- |" * (len(keys) + 2))
    for key, pts in sorted(series.items(), key=lambda kv: [float(v) for v in kv[0]]):
        pts.sort()
        cross, bracket = None, ""
        for (r0, v0), (r1, v1) in zip(pts, pts[1:]):
            if v0 < a.level <= v1:
                t = (a.level - v0) / (v1 - v0)
                cross = math.exp(math.log(r0) + t * (math.log(r1) - math.log(r0)))
                bracket = f"{r0:g} ({v0:.2f}) - {r1:g} ({v1:.2f})"
                break
        if cross is None:
            side = "below the grid" if pts[0][1] >= a.level else "above the grid"
            text = f"{side} ({pts[0][0]:g}: {pts[0][1]:.2f}, {pts[-1][0]:g}: {pts[-1][1]:.2f})"
        else:
            text = f"{cross:.3g}"
        print("| " + " | ".join(f"{float(v):g}" for v in key) + f" | {bracket} | {text} |")


if __name__ == "__main__":
    main()
