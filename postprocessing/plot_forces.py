#!/usr/bin/env python3
"""Plots of one or more VRSPH forces CSVs: Cd and Cl time histories, and the normalised PSD of Cl.

Writes OUT/PREFIX_coefficients.png (Cd and Cl against time) and OUT/PREFIX_cl_psd.png (PSD / max
against St = f L / U with --length and --velocity, else against frequency). The PSD is the one
`vrsph-post forces --psd` writes, so plot and statistics agree: give those CSVs with --psd, one per
run, or let the script run vrsph-post (--vrsph-post, by default the one next to this script or on
PATH). Without either the PSD plot is left out, with a message.
"""
import argparse
import csv
import os
import shutil
import subprocess
import sys
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read_csv(path):
    """Rows of a CSV with blank and '#' lines skipped, keys lower-cased (as vrsph-post reads it)."""
    with open(path, newline="") as f:
        lines = [ln for ln in f if ln.strip() and not ln.lstrip().startswith("#")]
    reader = csv.DictReader(lines)
    if reader.fieldnames is None:
        sys.exit(f"{path}: no header row")
    reader.fieldnames = [n.strip().lower() for n in reader.fieldnames]
    return list(reader)


def column(rows, name, path):
    try:
        return [float(r[name]) for r in rows]
    except KeyError:
        sys.exit(f"{path}: missing column '{name}'")


def read_forces(path, body):
    rows = read_csv(path)
    key = next((k for k in ("body", "mk") if rows and k in rows[0]), None)
    if body is not None:
        if key is None:
            sys.exit(f"{path}: --body given but the file has no 'body' or 'mk' column")
        rows = [r for r in rows if r[key].strip() == body]
        if not rows:
            sys.exit(f"{path}: no rows for body '{body}'")
    elif key is not None and len({r[key].strip() for r in rows}) > 1:
        sys.exit(f"{path}: the file holds several bodies; choose one with --body")
    data = sorted(zip(column(rows, "time", path), column(rows, "cd", path), column(rows, "cl", path)))
    return [list(c) for c in zip(*data)] if data else ([], [], [])


def find_vrsph_post(given):
    if given:
        return given
    here = os.path.join(os.path.dirname(os.path.abspath(__file__)), "vrsph-post")
    return here if os.access(here, os.X_OK) else shutil.which("vrsph-post")


def psd_from_vrsph_post(exe, forces, args, workdir, i):
    out = os.path.join(workdir, f"psd_{i}.csv")
    cmd = [exe, "forces", forces, "--from", str(args.from_), "--psd", out]
    if args.body is not None:
        cmd += ["--body", args.body]
    if args.nseg:
        cmd += ["--nseg", str(args.nseg)]
    result = subprocess.run(cmd, capture_output=True, text=True)
    if result.returncode != 0:
        sys.exit(f"{' '.join(cmd)} failed:\n{result.stderr}")
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("forces", nargs="+", help="forces CSVs (time,cd,cl and optionally body/mk)")
    ap.add_argument("--labels", help="comma-separated legend labels, one per CSV (default: file names)")
    ap.add_argument("--body", help="select the rows whose body/mk column equals MK")
    ap.add_argument("--from", dest="from_", type=float, default=0.0,
                    help="start of the analysed window (PSD); earlier times are shaded (default 0)")
    ap.add_argument("--psd", nargs="+", help="PSD CSVs of `vrsph-post forces --psd`, one per forces CSV")
    ap.add_argument("--vrsph-post", dest="vrsph_post", help="vrsph-post executable used when --psd is not given")
    ap.add_argument("--nseg", type=int, default=0, help="Welch segment length passed to vrsph-post")
    ap.add_argument("--length", type=float, help="reference length L: PSD against St = f L / U")
    ap.add_argument("--velocity", type=float, help="reference velocity U (with --length)")
    ap.add_argument("--fmax", type=float, help="upper limit of the PSD axis (St or Hz; default 4x the peak)")
    ap.add_argument("--out", default=".", help="output folder (default .)")
    ap.add_argument("--prefix", default="forces", help="output file prefix (default forces)")
    args = ap.parse_args()

    labels = args.labels.split(",") if args.labels else [os.path.basename(f) for f in args.forces]
    if len(labels) != len(args.forces):
        sys.exit(f"--labels has {len(labels)} names for {len(args.forces)} files")
    if args.psd and len(args.psd) != len(args.forces):
        sys.exit(f"--psd has {len(args.psd)} files for {len(args.forces)} forces CSVs")
    if (args.length is None) != (args.velocity is None):
        sys.exit("--length and --velocity go together")
    os.makedirs(args.out, exist_ok=True)

    fig, (ax_cd, ax_cl) = plt.subplots(2, 1, sharex=True, figsize=(8, 6))
    t_min, t_max = float("inf"), -float("inf")
    for path, label in zip(args.forces, labels):
        t, cd, cl = read_forces(path, args.body)
        if t:
            t_min, t_max = min(t_min, t[0]), max(t_max, t[-1])
        ax_cd.plot(t, cd, lw=0.8, label=label)
        ax_cl.plot(t, cl, lw=0.8, label=label)
    for ax, name in ((ax_cd, "$C_d$"), (ax_cl, "$C_l$")):
        if t_min < args.from_:  # the transient left out of the statistics
            ax.axvspan(t_min, args.from_, color="0.9", zorder=0)
        ax.set_ylabel(name)
        ax.grid(alpha=0.3)
    ax_cd.legend()
    if t_min < t_max:
        ax_cl.set_xlim(t_min, t_max)
    ax_cl.set_xlabel("time [s]")
    fig.tight_layout()
    coeff_png = os.path.join(args.out, f"{args.prefix}_coefficients.png")
    fig.savefig(coeff_png, dpi=120)
    plt.close(fig)
    print(coeff_png)

    with tempfile.TemporaryDirectory() as workdir:
        psd_files = args.psd
        if not psd_files:
            exe = find_vrsph_post(args.vrsph_post)
            if not exe:
                print("no --psd and no vrsph-post found: PSD plot left out", file=sys.stderr)
                return
            psd_files = [psd_from_vrsph_post(exe, f, args, workdir, i) for i, f in enumerate(args.forces)]
        scale = args.length / args.velocity if args.length is not None else 1.0
        fig, ax = plt.subplots(figsize=(8, 4))
        peaks = []
        for path, label in zip(psd_files, labels):
            rows = read_csv(path)
            f, p = column(rows, "frequency", path), column(rows, "psd", path)
            x = [v * scale for v in f]
            ax.plot(x, p, label=label)
            peak = max(range(1, len(p)), key=lambda k: p[k]) if len(p) > 1 else 0
            peaks.append(x[peak])  # the bin only; vrsph-post's st_frequency refines it
        ax.set_xlim(0, args.fmax if args.fmax else 4.0 * max(max(peaks), 1e-12))
        ax.set_xlabel("St = f L / U" if args.length is not None else "frequency [Hz]")
        ax.set_ylabel("PSD($C_l$) / max")
        ax.grid(alpha=0.3)
        ax.legend()
        fig.tight_layout()
        psd_png = os.path.join(args.out, f"{args.prefix}_cl_psd.png")
        fig.savefig(psd_png, dpi=120)
        plt.close(fig)
        print(psd_png)


if __name__ == "__main__":
    main()
