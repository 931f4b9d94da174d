#!/usr/bin/env python3
"""The cost of a case before running it: `vrsph gencase` gives each subdomain's particles (buffers
and margins included) and h; each subdomain's stable step is estimated from the acoustic limit
CFL h / c0 (and the viscous limit 0.125 h^2 / nu with --nu), its level as local time stepping
would choose it (round of log2 against the finest, coupled levels one apart), and from those the
local steps to --tmax, the particle-steps with LTS off and on, N_step and the theoretical
speed-up, and the wall time at --rate particle-steps per second (measure the rate on the same card
and case family first: docs/results/gpu-throughput.md, vrsph-bench-gpu).

Usage: bench/estimate-cost.py CASE.xml --tmax T [--cfl 0.2] [--nu NU] [--rate 1e8] [--vrsph build/vrsph]
The flow's own speed and the sound speed's headroom (c0 + max |v|) are left out: a lower bound
on the steps by that share (about 10% for c0 = 10 U).
"""
import argparse
import json
import math
import os
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("case")
    ap.add_argument("--tmax", type=float, required=True)
    ap.add_argument("--cfl", type=float, default=0.2)
    ap.add_argument("--nu", type=float, default=0.0, help="kinematic viscosity (the viscous limit)")
    ap.add_argument("--rate", type=float, default=1e8, help="particle-steps per second of the machine")
    ap.add_argument("--vrsph", default=os.path.join(ROOT, "build", "vrsph"))
    a = ap.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        p = subprocess.run([a.vrsph, "gencase", a.case, "-o", tmp], capture_output=True, text=True)
        if p.returncode != 0:
            sys.exit(p.stderr.strip())
        with open(os.path.join(tmp, "gencase.json")) as f:
            g = json.load(f)
    c0 = g["speedsound"]
    sds = g["subdomains"]
    dts = []
    for s in sds:
        dt = a.cfl * s["h"] / c0
        if a.nu > 0:
            dt = min(dt, 0.125 * s["h"] ** 2 / a.nu)
        dts.append(dt)
    dt_min = min(dts)
    levels = [max(0, round(math.log2(dt / dt_min))) for dt in dts]
    # Coupled (parent and child) levels at most one apart, the coarser lowered.
    for _ in sds:
        for i, s in enumerate(sds):
            par = s.get("parent", -1)
            if par is not None and par >= 0 and levels[par] > levels[i] + 1:
                levels[par] = levels[i] + 1
    finest_steps = a.tmax / dt_min
    n = [s["particles"]["total"] for s in sds]
    print(f"{a.case}: {sum(n):,} particles in {len(sds)} subdomains, c0 {c0:g}, CFL {a.cfl:g}")
    print("| subdomain | dp | particles | in buffers and margins | stable step | level | local steps to t |")
    print("|---|---|---|---|---|---|---|")
    off = on = 0.0
    for i, s in enumerate(sds):
        steps = finest_steps / 2 ** levels[i]
        off += n[i] * finest_steps
        on += n[i] * steps
        r = s.get("vres_roles")
        shell = f"{(r['buffer'] + r['margin']) / n[i]:.0%}" if r else "-"
        print(f"| {i} | {s['dp']:.4g} | {n[i]:,} | {shell} | {dts[i]:.3g} | {levels[i]} | {steps:.3g} |")
    print(f"particle-steps: {off:.3g} with LTS off, {on:.3g} on; N_step {finest_steps:.3g} / {on / sum(n):.3g}, "
          f"theoretical speed-up {off / on:.2f}")
    print(f"at {a.rate:.3g} particle-steps/s: {off / a.rate / 3600:.2f} h off, {on / a.rate / 3600:.2f} h on")


if __name__ == "__main__":
    main()
