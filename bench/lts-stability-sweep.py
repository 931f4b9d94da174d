#!/usr/bin/env python3
"""Local time stepping under an impact: a VRes case run at several CFL numbers, uniform stepping
(--lts off) and LTS with each level rule, and a table of which runs survive, how often the guard
repeated a global step, and the error against the uniform run at the same CFL number
(docs/results/lts.md, validation 2).

Each run is a copy of CASE with CFLnumber set, TimeOut --timeout (diagnostics.csv, whose rows
give the front, comes with each frame), <lts levelrule> set and a pressure probe at --probe X,Y,Z sampled every --interval. Per run: status, global steps,
repeats, solver wall seconds, the surge front (largest fluid x below z = 0.1, from
diagnostics.csv: the largest xmax of the subdomains at the sample time; only right while the
front is the rightmost fluid, before the impact) at the --front-times, the probe's peak pressure
and its impulse over --impulse T0,T1, and the guard's closest approach (run.json lts.guard_peak: the largest
step in use / stable step of a local step, and when) with the times of the repeated global steps.
--coefsound C sets the case's c0 = C sqrt(g H) (a lower c0 brings the impact's change of the
criteria within a global step closer to the margin), --margin M its <lts repeatmargin>.

Usage: bench/lts-stability-sweep.py [CASE.xml] [--cfl 0.1,0.2,0.3,0.4] [--rules round,floor]
       [--timemax 0.5] [--timeout 0.01] [--coefsound C] [--margin M] [--vrsph build/vrsph] [--threads N] [--gpu] [--out DIR] [--json FILE]
"""
import argparse
import json
import os
import subprocess
import sys
import xml.etree.ElementTree as ET

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from caseedit import front_series, read_rows, set_probes  # noqa: E402


def write_case(src, dst, cfl, rule, timeout, probe, interval, coefsound=None, margin=None):
    tree = ET.parse(src)
    root = tree.getroot()
    ex = root.find("execution")
    params = ex.find("parameters")
    for p in params.findall("parameter"):
        if p.get("key") == "CFLnumber":
            p.set("value", str(cfl))
        if p.get("key") == "TimeOut":
            p.set("value", str(timeout))
    c = root.find("casedef/constantsdef/cflnumber")
    if c is not None:
        c.set("value", str(cfl))
    lts = ex.find("lts")
    if lts is None:
        lts = ET.SubElement(ex, "lts")
    lts.set("active", "true")  # --lts on|off decides per run
    lts.set("levelrule", rule)
    if margin is not None:
        lts.set("repeatmargin", str(margin))
    if coefsound is not None:
        cs = root.find("casedef/constantsdef/coefsound")
        if cs is None:
            sys.exit(f"{src}: no casedef/constantsdef/coefsound to set")
        cs.set("value", str(coefsound))
    set_probes(root, interval, [("point", {"name": "wall", "x": probe[0], "y": probe[1], "z": probe[2]})])
    tree.write(dst)


def interp(series, t):
    for (t0, x0), (t1, x1) in zip(series, series[1:]):
        if t0 <= t <= t1:
            return x0 + (x1 - x0) * (t - t0) / (t1 - t0) if t1 > t0 else x0
    return float("nan")


def probe_series(out):
    ts, ps = [], []
    for r in read_rows(os.path.join(out, "probes.csv")):
        if r["p"] != "nan":
            ts.append(float(r["time"]))
            ps.append(float(r["p"]))
    return ts, ps


def run_one(a, case, out, lts):
    cmd = [a.vrsph, "run", case, "-o", out, "--lts", lts, "-q", "--timemax", str(a.timemax)]
    if a.threads:
        cmd += ["--threads", str(a.threads)]
    if a.gpu:
        cmd += ["--gpu"]
    rc = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    with open(os.path.join(out, "run.json")) as f:
        j = json.load(f)
    phases = j["wall_seconds"]["per_phase"]
    ts, ps = probe_series(out)
    t0, t1 = a.impulse
    impulse = sum(0.5 * (ps[k] + ps[k - 1]) * (ts[k] - ts[k - 1]) for k in range(1, len(ts))
                  if ts[k - 1] >= t0 and ts[k] <= t1)
    fronts = front_series(out)
    res = {"exit": rc.returncode, "status": j["status"], "diagnosis": j.get("diagnosis", ""),
           "time": j["steps"]["simulated_time"], "global_steps": j["steps"]["global"],
           "repeats": j["lts"].get("repeated_global_steps", 0),
           "keep_seconds": j["lts"].get("keep_state_seconds", 0.0),
           "repeat_seconds": j["lts"].get("repeated_attempt_seconds", 0.0),
           "repeat_times": [r["checked_at"] for r in j["lts"].get("repeats_first", [])],
           "guard_peak": j["lts"].get("guard_peak"),
           "wall": sum(v for k, v in phases.items() if k != "output"),
           "front": [interp(fronts, t) for t in a.front_times],
           "peak": max(ps) if ps else float("nan"), "impulse": impulse}
    return res


def pct(x, ref):
    return 100 * (x - ref) / ref if ref else float("nan")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("case", nargs="?", default="examples/vres2d/vres_dambreak2d.xml")
    ap.add_argument("--cfl", default="0.1,0.2,0.3,0.4")
    ap.add_argument("--rules", default="round,floor")
    ap.add_argument("--timemax", type=float, default=0.5)
    ap.add_argument("--vrsph", default="build/vrsph")
    ap.add_argument("--gpu", action="store_true", help="every run on the GPU backend (vrsph run --gpu)")
    ap.add_argument("--threads", type=int)
    ap.add_argument("--probe", default="0.99,0,0.03")
    ap.add_argument("--interval", type=float, default=0.001)
    ap.add_argument("--timeout", type=float, default=0.01)
    ap.add_argument("--front-times", default="0.25,0.3,0.35")
    ap.add_argument("--impulse", default="0.38,0.5")
    ap.add_argument("--coefsound", type=float, help="the case's coefsound instead of its own (c0 = coefsound sqrt(g H))")
    ap.add_argument("--margin", type=float, help="<lts repeatmargin> instead of the default 1.25")
    ap.add_argument("--out", default="out/lts-sweep")
    ap.add_argument("--json")
    a = ap.parse_args()
    a.probe = [float(v) for v in a.probe.split(",")]
    a.front_times = [float(v) for v in a.front_times.split(",")]
    a.impulse = [float(v) for v in a.impulse.split(",")]
    rows = []
    for cfl in [float(v) for v in a.cfl.split(",")]:
        ref = None
        for rule in ["off"] + a.rules.split(","):
            name = f"cfl{cfl:g}_{rule}"
            d = os.path.join(a.out, name)
            os.makedirs(d, exist_ok=True)
            case = os.path.join(a.out, name + ".xml")
            write_case(a.case, case, cfl, rule if rule != "off" else "round", a.timeout, a.probe, a.interval,
                       a.coefsound, a.margin)
            r = run_one(a, case, d, "off" if rule == "off" else "on")
            r.update({"cfl": cfl, "rule": rule})
            if rule == "off":
                ref = r
            r["front_err"] = [pct(x, y) for x, y in zip(r["front"], ref["front"])]
            r["peak_err"] = pct(r["peak"], ref["peak"])
            r["impulse_err"] = pct(r["impulse"], ref["impulse"])
            rows.append(r)
            print(f"{name}: {r['status']} t={r['time']:.4g} steps {r['global_steps']} repeats {r['repeats']} "
                  f"wall {r['wall']:.1f} s", file=sys.stderr)
    print("| CFL | stepping | status | global steps | repeats | solver wall (s) | keep state (s) | repeated "
          "attempts (s) | guard peak dt/dt_stable at t (s) | repeats from-to (s) | front vs off (%) | peak p (Pa) | "
          "vs off (%) | impulse (Pa s) | vs off (%) |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        fr = "/".join(f"{e:+.2f}" for e in r["front_err"])
        g = r["guard_peak"]
        gp = f"{g['ratio']:.3f} at {g['checked_at']:.4f}" if g else "-"
        rt = f"{min(r['repeat_times']):.4f}-{max(r['repeat_times']):.4f}" if r["repeat_times"] else "-"
        print(f"| {r['cfl']:g} | {r['rule'] if r['rule'] == 'off' else 'LTS ' + r['rule']} | {r['status']} | "
              f"{r['global_steps']} | {r['repeats']} | {r['wall']:.1f} | {r['keep_seconds']:.2f} | "
              f"{r['repeat_seconds']:.2f} | {gp} | {rt} | {fr} | {r['peak']:.0f} | {r['peak_err']:+.1f} | {r['impulse']:.1f} | "
              f"{r['impulse_err']:+.1f} |")
    for r in rows:
        if r["diagnosis"]:
            print(f"\ncfl {r['cfl']:g} {r['rule']}: {r['diagnosis']}")
    if a.json:
        with open(a.json, "w") as f:
            json.dump(rows, f, indent=1)


if __name__ == "__main__":
    main()
