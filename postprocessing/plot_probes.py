#!/usr/bin/env python3
"""Profiles along a line probe from `vrsph-post probes --csv` tables: time mean and rms of chosen
fields against x, y, z, arc length s (from the first point) or index, several runs overlaid.

Writes one PNG with a row per field: mean on the left, rms on the right. Points that were never
inside the fluid (nan) leave gaps.
"""
import argparse
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

FIELDS = ("vx", "vy", "vz", "p", "rho")


def read_profile(path, probe):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        sys.exit(f"{path}: no rows")
    names = sorted({r["probe"] for r in rows})
    if probe is None:
        if len(names) > 1:
            sys.exit(f"{path}: several probes ({', '.join(names)}); choose one with --probe")
        probe = names[0]
    rows = sorted((r for r in rows if r["probe"] == probe), key=lambda r: int(r["index"]))
    if not rows:
        sys.exit(f"{path}: no probe '{probe}' (probes: {', '.join(names)})")
    return probe, rows


def axis_values(rows, axis):
    if axis == "index":
        return [int(r["index"]) for r in rows]
    if axis in ("x", "y", "z"):
        return [float(r[axis]) for r in rows]
    pts = [(float(r["x"]), float(r["y"]), float(r["z"])) for r in rows]
    s = [0.0]
    for a, b in zip(pts, pts[1:]):
        s.append(s[-1] + math.dist(a, b))
    return s


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("stats", nargs="+", help="per-point CSVs of `vrsph-post probes --csv`")
    ap.add_argument("--labels", help="comma-separated legend labels, one per CSV (default: file names)")
    ap.add_argument("--probe", help="probe name (needed when a table holds several)")
    ap.add_argument("--field", nargs="+", default=["vx"], choices=FIELDS, help="fields to plot (default vx)")
    ap.add_argument("--axis", default="x", choices=("x", "y", "z", "s", "index"),
                    help="abscissa: a coordinate, arc length s or the sample index (default x)")
    ap.add_argument("--length", type=float, default=1.0, help="divide the abscissa by L (not for index)")
    ap.add_argument("--scale", type=float, default=1.0, help="divide the field values by S (e.g. U)")
    ap.add_argument("--out", help="output PNG (default profile_PROBE.png)")
    args = ap.parse_args()

    labels = args.labels.split(",") if args.labels else [os.path.basename(f) for f in args.stats]
    if len(labels) != len(args.stats):
        sys.exit(f"--labels has {len(labels)} names for {len(args.stats)} files")

    fig, axes = plt.subplots(len(args.field), 2, squeeze=False, sharex=True,
                             figsize=(10, 2.8 * len(args.field) + 0.6))
    probe = args.probe
    for path, label in zip(args.stats, labels):
        probe, rows = read_profile(path, probe)
        x = axis_values(rows, args.axis)
        if args.axis != "index":
            x = [v / args.length for v in x]
        for row, field in enumerate(args.field):
            for col, stat in enumerate(("mean", "rms")):
                y = [float(r[f"{field}_{stat}"]) / args.scale for r in rows]
                axes[row][col].plot(x, y, marker=".", ms=3, lw=1, label=label)
    for row, field in enumerate(args.field):
        for col, stat in enumerate(("mean", "rms")):
            ax = axes[row][col]
            ax.set_ylabel(f"{field} {stat}" + (f" / {args.scale:g}" if args.scale != 1.0 else ""))
            ax.grid(alpha=0.3)
    xlabel = args.axis + (f" / {args.length:g}" if args.length != 1.0 and args.axis != "index" else "")
    for ax in axes[-1]:
        ax.set_xlabel(xlabel)
    axes[0][0].legend()
    fig.suptitle(f"probe {probe}")
    fig.tight_layout()
    out = args.out or f"profile_{probe}.png"
    if os.path.dirname(out):
        os.makedirs(os.path.dirname(out), exist_ok=True)
    fig.savefig(out, dpi=120)
    plt.close(fig)
    print(out)


if __name__ == "__main__":
    main()
