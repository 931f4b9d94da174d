#!/usr/bin/env python3
"""Dam-break surge front from a VRSPH run's diagnostics.csv, against Martin & Moyce (1952).

Z = x_front / a and T = t sqrt(2 g / a), with x_front the largest x of the fluid (the wall face
half a spacing in front of the wall particles cancels the particle's own half extent).
Writes dambreak_front.csv and dambreak_front.png to --out and prints a JSON summary.
"""
import argparse
import csv
import json
import math
import os
import sys

import numpy as np

MARTIN_MOYCE = [(0.832, 1.217), (1.219, 1.474), (1.997, 2.292), (3.345, 4.134), (5.091, 6.980),
                (7.439, 10.963), (9.237, 13.970)]


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("diagnostics", help="diagnostics.csv of the run")
    ap.add_argument("--width", type=float, required=True, help="column width a (m)")
    ap.add_argument("--wall", type=float, default=0.0, help="x of the left wall face (m)")
    ap.add_argument("--length", type=float, default=math.inf,
                    help="x of the far wall: reference points beyond it are not compared")
    ap.add_argument("--g", type=float, default=9.81)
    ap.add_argument("--out", default=".")
    args = ap.parse_args()

    with open(args.diagnostics) as f:
        rows = list(csv.DictReader(f))
    if not rows:
        sys.exit(f"{args.diagnostics}: no rows")
    # One row per subdomain and time (variable resolution: several): the front is the largest xmax
    # at each time over the subdomains holding fluid (an empty one has empty fields).
    front = {}
    for r in rows:
        if r["xmax"] != "":
            ti = float(r["time"])
            front[ti] = max(front.get(ti, -math.inf), float(r["xmax"]))
    t = np.array(sorted(front))
    x = np.array([front[ti] for ti in t])
    a = args.width
    T = t * math.sqrt(2 * args.g / a)
    Z = (x - args.wall) / a

    os.makedirs(args.out, exist_ok=True)
    with open(os.path.join(args.out, "dambreak_front.csv"), "w") as f:
        f.write("time,T,x_front,Z\n")
        for ti, Ti, xi, Zi in zip(t, T, x, Z):
            f.write(f"{ti:.6g},{Ti:.6g},{xi:.6g},{Zi:.6g}\n")

    compare = []
    for Tr, Zr in MARTIN_MOYCE:
        if Tr <= T[-1] and Zr * a + args.wall < args.length:
            Zs = float(np.interp(Tr, T, Z))
            compare.append({"T": Tr, "Z_vrsph": round(Zs, 4), "Z_martin_moyce": Zr,
                            "error_percent": round(100 * (Zs - Zr) / Zr, 2)})
    print(json.dumps({"points": compare}, indent=2))

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.plot(T, Z, "-", label="VRSPH")
    ax.plot([p[0] for p in MARTIN_MOYCE], [p[1] for p in MARTIN_MOYCE], "ko", label="Martin & Moyce 1952")
    ax.set_xlabel(r"$T = t\sqrt{2g/a}$")
    ax.set_ylabel(r"$Z = x_{front}/a$")
    ax.set_xlim(0, max(T[-1], 1))
    ax.set_ylim(0, max(Z.max(), 1) * 1.1)
    ax.grid(alpha=0.3)
    ax.legend()
    fig.tight_layout()
    png = os.path.join(args.out, "dambreak_front.png")
    fig.savefig(png, dpi=120)
    print(f"wrote {png}", file=sys.stderr)


if __name__ == "__main__":
    main()
