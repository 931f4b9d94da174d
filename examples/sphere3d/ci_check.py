#!/usr/bin/env python3
"""The sphere's CI-sized version (a few seconds on 2 cores): make_case.py at root D/dx 4 with no
refinement box, 2 D upstream, 4 D downstream, a 4 D period, the inlet ramped over 0.25, run to
t = 1 with `vrsph run` (13 s on 2 cores), then `vrsph-post forces --transverse-lift` on its forces.
It checks the pipeline more than the physics (4 particles across the sphere; docs/results/sphere-re300.md
has the GPU runs): the run ends, nothing leaves the domain, a force row comes at every step, the
transverse force stays small against the drag (the flow is symmetric but for the sphere's small
offset), the post-processor reads the file, and the impulse of the drag over the start, the
integral of fx dt, is that of a sphere in a flow accelerated from rest to U, (1 + C_a) rho V U with
the potential-flow added mass C_a = 1/2 (0.7854; measured 0.7851 on 2026-12-25), within 25%: the
drag's own impulse, the 4.9% blockage and the coarse sphere move it, a broken force or inlet does
not stay within.

    ci_check.py --vrsph build/vrsph --post build/postprocessing/vrsph-post --out DIR
"""
import argparse
import csv
import json
import math
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
RAMP, TMAX = 0.25, 1.0


def fail(msg):
    print("sphere3d CI check: FAILED:", msg)
    sys.exit(1)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--vrsph", required=True)
    ap.add_argument("--post", required=True)
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    xml = os.path.join(a.out, "sphere_ci.xml")
    with open(xml, "w") as f:
        subprocess.run([sys.executable, os.path.join(HERE, "make_case.py"), "--ddx", "4", "--levels", "0",
                        "--upstream", "2", "--downstream", "4", "--lateral", "4", "--tmax", str(TMAX),
                        "--timeout", str(TMAX), "--ramp", str(RAMP)], stdout=f, check=True)
    run = os.path.join(a.out, "run")
    r = subprocess.run([a.vrsph, "run", xml, "-o", run, "-q"], capture_output=True, text=True)
    if r.returncode != 0:
        fail(f"vrsph run exited {r.returncode}: {r.stderr.strip()[-500:]}")
    j = json.load(open(os.path.join(run, "run.json")))
    if j["excluded"]["total"] != 0:
        fail(f"{j['excluded']['total']} particles left the domain: {j['excluded']['by_reason']}")
    rows = list(csv.DictReader(open(os.path.join(run, "forces.csv"))))
    steps = j["steps"]["global"]
    if len(rows) < steps:
        fail(f"{len(rows)} force rows for {steps} steps")
    t = [float(r["time"]) for r in rows]
    fx = [float(r["fx"]) for r in rows]
    impulse = sum(0.5 * (fx[i] + fx[i + 1]) * (t[i + 1] - t[i]) for i in range(len(t) - 1))
    expected = 1.5 * math.pi / 6  # (1 + C_a) rho V U, D = U = rho = 1
    ft = max(math.hypot(float(r["fy"]), float(r["fz"])) for r in rows)
    print(f"sphere3d CI check: {j['particles']['initial_fluid']} fluid particles, {steps} steps; impulse of fx "
          f"{impulse:.4f} against (1 + C_a) rho V U = {expected:.4f}; largest transverse force {ft:.3g}, "
          f"largest fx {max(fx):.4g}")
    if not abs(impulse - expected) <= 0.25 * expected:
        fail(f"impulse {impulse} not within 25% of {expected}")
    if ft > 0.05 * max(fx):
        fail(f"transverse force {ft} above 5% of the largest drag {max(fx)}")
    p = subprocess.run([a.post, "forces", os.path.join(run, "forces.csv"), "--from", "0.5", "--length", "1",
                        "--velocity", "1", "--transverse-lift"], capture_output=True, text=True)
    if p.returncode != 0 or "cd_mean" not in p.stdout:
        fail(f"vrsph-post forces exited {p.returncode}: {p.stderr.strip()[-300:]}")
    print("sphere3d CI check: passed")


if __name__ == "__main__":
    main()
