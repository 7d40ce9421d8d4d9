#!/usr/bin/python3
"""A sweep's summary as a Markdown table: one row per finished point, the columns asked for, each
with its error (+-) where the summary has one.

    /usr/bin/python3 scripts/summary_table.py FOLDER/summary.csv COL [COL ...]

A column name may end in :N to print N significant digits (default 3).
"""
import csv
import math
import sys


def cell(row, col, digits):
    v = row.get(col, "")
    if v == "":
        return ""
    try:
        x = float(v)
    except ValueError:
        return v
    text = f"{x:.{digits}g}"
    e = row.get(col + "_error", "")
    if e != "" and math.isfinite(float(e)) and float(e) > 0:
        text += f" +- {float(e):.2g}"
    return text


def main():
    if len(sys.argv) < 3:
        print(__doc__, file=sys.stderr)
        sys.exit(2)
    path, cols = sys.argv[1], sys.argv[2:]
    try:
        rows = list(csv.DictReader(open(path)))
    except OSError as e:
        print(f"summary_table.py: {path}: {e.strerror}", file=sys.stderr)
        sys.exit(2)
    spec = [(c.split(":")[0], int(c.split(":")[1]) if ":" in c else 3) for c in cols]
    missing = [c for c, _ in spec if rows and c not in rows[0]]
    if missing:
        print(f"summary_table.py: {path}: no column {', '.join(missing)}", file=sys.stderr)
        sys.exit(2)
    print("| " + " | ".join(c for c, _ in spec) + " |")
    print("|" + " --- |" * len(spec))
    for r in rows:
        if r["status"] == "ok":
            print("| " + " | ".join(cell(r, c, d) for c, d in spec) + " |")


if __name__ == "__main__":
    main()
