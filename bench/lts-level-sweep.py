#!/usr/bin/env python3
"""Local time stepping against the number of levels (docs/results/lts.md, validation 3): uniform
flow U = 1 through a periodic unit square (examples/vres2d/vres_periodic2d.xml) with 1, 2 or 3
nested refinement boxes (dpratio 2 each, so 2, 3 or 4 levels), each run with --lts off and on by
bench/lts-speedup.py; a table of the measured, theoretical (N_step) and achievable speed-ups, and a
plot of them against the level count.

Boxes (x and z alike): [0.3, 0.7] alone; [0.2, 0.8] > [0.35, 0.65]; [0.15, 0.85] > [0.3, 0.7] >
[0.4, 0.6].

Usage: bench/lts-level-sweep.py [--timemax 0.05] [--vrsph build/vrsph] [--threads N] [--out DIR]
       [--plot FILE.png] [--json FILE]
"""
import argparse
import json
import os
import subprocess
import sys
import xml.etree.ElementTree as ET

NESTS = {
    2: [(0.3, 0.7)],
    3: [(0.2, 0.8), (0.35, 0.65)],
    4: [(0.15, 0.85), (0.3, 0.7), (0.4, 0.6)],
}


def write_case(src, dst, boxes):
    tree = ET.parse(src)
    root = tree.getroot()
    casedef = root.find("casedef")
    casedef.remove(casedef.find("vres"))
    parent = ET.SubElement(casedef, "vres")
    for lo, hi in boxes:
        b = ET.SubElement(parent, "bufferbox")
        ET.SubElement(b, "dpratio", {"v": "2"})
        ET.SubElement(b, "point", {"x": str(lo), "y": "0", "z": str(lo)})
        ET.SubElement(b, "size", {"x": str(hi - lo), "y": "0", "z": str(hi - lo)})
        parent = b
    tree.write(dst)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--case", default="examples/vres2d/vres_periodic2d.xml")
    ap.add_argument("--timemax", type=float, default=0.05)
    ap.add_argument("--vrsph", default="build/vrsph")
    ap.add_argument("--threads", type=int)
    ap.add_argument("--out", default="out/lts-levels")
    ap.add_argument("--plot")
    ap.add_argument("--json")
    a = ap.parse_args()
    here = os.path.dirname(os.path.abspath(__file__))
    os.makedirs(a.out, exist_ok=True)
    rows = []
    for levels, boxes in NESTS.items():
        case = os.path.join(a.out, f"levels{levels}.xml")
        write_case(a.case, case, boxes)
        res = os.path.join(a.out, f"levels{levels}.json")
        cmd = [sys.executable, os.path.join(here, "lts-speedup.py"), case, "--vrsph", a.vrsph, "--timemax",
               str(a.timemax), "--out", os.path.join(a.out, f"levels{levels}"), "--json", res]
        if a.threads:
            cmd += ["--threads", str(a.threads)]
        subprocess.run(cmd, check=True)
        with open(res) as f:
            r = json.load(f)
        r["levels"] = levels
        rows.append(r)
    print("\n| levels | particles | N_step off / on | solver wall off / on (s) | measured | theoretical | "
          "achievable | measured / achievable | measured / theoretical |")
    print("|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        parts = "+".join(str(s["particles"]) for s in r["subdomains"])
        print(f"| {r['levels']} | {parts} | {r['n_step_off']:.0f} / {r['n_step_on']:.1f} | {r['wall_off']:.1f} / "
              f"{r['wall_on']:.1f} | {r['measured']:.3f} | {r['theoretical']:.3f} | {r['achievable']:.3f} | "
              f"{r['measured'] / r['achievable']:.3f} | {r['measured'] / r['theoretical']:.3f} |")
    if a.json:
        with open(a.json, "w") as f:
            json.dump(rows, f, indent=1)
    if a.plot:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        x = [r["levels"] for r in rows]
        fig, ax = plt.subplots(figsize=(5, 3.6))
        for key, style in (("theoretical", "o-"), ("achievable", "s--"), ("measured", "^-")):
            ax.plot(x, [r[key] for r in rows], style, label=key)
        ax.set_xlabel("levels")
        ax.set_ylabel("speed-up of LTS over uniform stepping")
        ax.set_xticks(x)
        ax.grid(alpha=0.3)
        ax.legend()
        fig.tight_layout()
        fig.savefig(a.plot, dpi=120)


if __name__ == "__main__":
    main()
