#!/usr/bin/env python3
"""Relative viscosity of a LAMMPS peer run (scenes/peer/in.peer) from its log.

in.peer prints `step time v_sxz` every 1000 steps; eta_r = sxz / (eta0 rate), solvent not included
(as thicken reports it). The mean is over strain >= STRAIN_MIN, and its standard error comes from
blocks of one strain unit, which are about independent at these rates.
  validation/peer_eta.py LOG [RATE=5] [STRAIN_MIN=5]
"""
import math
import sys


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    log = sys.argv[1]
    try:
        rate = float(sys.argv[2]) if len(sys.argv) > 2 else 5.0
        strain_min = float(sys.argv[3]) if len(sys.argv) > 3 else 5.0
    except ValueError as e:
        sys.exit(f"peer_eta.py: RATE and STRAIN_MIN must be numbers ({e})")
    if rate <= 0:
        sys.exit(f"peer_eta.py: RATE must be positive, not {rate:g}")
    blocks, loop = {}, None
    try:
        lines = open(log).read().splitlines()
    except OSError as e:
        sys.exit(f"peer_eta.py: {log}: {e.strerror}")
    for line in lines:
        f = line.split()
        if line.startswith("Loop time"):
            loop = float(f[3])
        if len(f) != 3:
            continue
        try:
            t, sxz = float(f[1]), float(f[2])
        except ValueError:
            continue
        strain = rate * t
        if strain >= strain_min:
            blocks.setdefault(int(strain), []).append(sxz / rate)
    full = sorted(len(v) for v in blocks.values())[len(blocks) // 2] if blocks else 0
    means = [sum(v) / len(v) for _, v in sorted(blocks.items()) if 2 * len(v) >= full]  # no stub blocks
    if len(means) < 2:
        sys.exit(f"peer_eta.py: {log}: fewer than two strain units beyond strain {strain_min}")
    m = sum(means) / len(means)
    se = math.sqrt(sum((x - m) ** 2 for x in means) / (len(means) - 1) / len(means))
    print(f"eta_r {m:.1f} +- {se:.1f} over {len(means)} strain units from strain {strain_min:g}; loop time {loop} s")


if __name__ == "__main__":
    main()
