#!/usr/bin/env python3
"""Local time stepping against uniform stepping on one case: runs `vrsph run CASE --lts off` and
`--lts on` one after the other on the same machine (timings are compared only as ratios of one
invocation) and prints, from the two run.json files, each subdomain's particles, local steps and
wall time, the seed's N_step = sum_i Np_i Nstep_i / sum_i Np_i, and three speed-ups:

  measured     wall(off) / wall(on), the solver's phases (output excluded);
  theoretical  N_step(off) / N_step(on), the seed's Table II measure;
  achievable   sum_i n_i(off) t_i / sum_i n_i(on) t_i + the VR phase, with t_i each subdomain's
               wall time per local step in the off run, and the VR phase's time taken as in the off
               run scaled by the interfaces' exchanges: each parent-child interface exchanges once
               per step of its child (all weighted alike), so a coarse interface exchanges less
               often under LTS.

On the GPU a phase returns before its kernels end, so its time lands on whichever later call
waits on the device: give --sync-timing (each phase's clock then waits for the device, `vrsph run
--sync-timing`) for per-subdomain times, and so an achievable figure, that hold. It removes the
overlap of host and device work, so its measured ratio is that of two synchronised runs.

With --uniform UNIFORM.xml (the same case without <vres>, at the finest subdomain's resolution) it
runs that case too, third, and prints the headline of the LTS issue: the uniform run's wall time over
each VRes run's, beside the ideal figure sum Np Nstep (uniform) / sum_i Np_i Nstep_i (VRes), which a
backend whose cost per particle-step did not depend on the subdomain's size and had no VR phase
would reach.

Usage: bench/lts-speedup.py CASE.xml [--vrsph build/vrsph] [--timemax T] [--threads N] [--gpu]
       [--sync-timing] [--uniform UNIFORM.xml] [--out DIR] [--json FILE]
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile


def run(vrsph, case, out, lts, timemax, threads, gpu, sync):
    cmd = [vrsph, "run", case, "-o", out, "--lts", lts, "-q"] + (["--gpu"] if gpu else [])
    cmd += ["--sync-timing"] if sync else []
    if timemax:
        cmd += ["--timemax", str(timemax)]
    if threads:
        cmd += ["--threads", str(threads)]
    r = subprocess.run(cmd)
    if r.returncode != 0:
        sys.exit(f"lts-speedup: {' '.join(cmd)} exited with {r.returncode}")
    with open(os.path.join(out, "run.json")) as f:
        return json.load(f)


def solver_seconds(j):
    phases = j["wall_seconds"]["per_phase"]
    return sum(v for k, v in phases.items() if k != "output")


def subdomains(j):
    sds = j.get("subdomains")
    if sds:
        return sds
    # A single-resolution case: one subdomain, its steps the global ones.
    return [{"index": 0, "particles": j["particles"]["final_total"], "local_steps": j["steps"]["global"],
             "wall_seconds": solver_seconds(j), "level": {"min": 0, "max": 0, "mean": 0}}]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("case")
    ap.add_argument("--vrsph", default="build/vrsph")
    ap.add_argument("--timemax", type=float)
    ap.add_argument("--threads", type=int)
    ap.add_argument("--gpu", action="store_true", help="both runs on the GPU backend (vrsph run --gpu)")
    ap.add_argument("--sync-timing", action="store_true",
                    help="each phase's clock waits for the device (vrsph run --sync-timing): GPU per-subdomain times")
    ap.add_argument("--uniform", help="the same case at the finest resolution, no <vres>: also run, third")
    ap.add_argument("--out", help="folder for the runs (default: a temporary one)")
    ap.add_argument("--json", help="write the table as JSON here too")
    a = ap.parse_args()
    root = a.out or tempfile.mkdtemp(prefix="vrsph_lts_")
    off = run(a.vrsph, a.case, os.path.join(root, "off"), "off", a.timemax, a.threads, a.gpu, a.sync_timing)
    on = run(a.vrsph, a.case, os.path.join(root, "on"), "on", a.timemax, a.threads, a.gpu, a.sync_timing)
    so, sn = subdomains(off), subdomains(on)
    np_ = [s["particles"] for s in so]
    nstep = {k: sum(p * s["local_steps"] for p, s in zip(np_, v)) / sum(np_) for k, v in (("off", so), ("on", sn))}
    t_step = [s["wall_seconds"] / max(s["local_steps"], 1) for s in so]
    vr_off = off["wall_seconds"]["per_phase"].get("VR", 0.0)
    # Each parent-child interface exchanges once per step of its child, all weighted alike.
    children = [i for i, s in enumerate(so) if s.get("parent", -1) >= 0]
    ex_off = sum(so[i]["local_steps"] for i in children)
    vr_on = vr_off * sum(sn[i]["local_steps"] for i in children) / ex_off if ex_off else 0.0
    achievable = (sum(s["local_steps"] * t for s, t in zip(so, t_step)) + vr_off) / (
        sum(s["local_steps"] * t for s, t in zip(sn, t_step)) + vr_on)
    w_off, w_on = solver_seconds(off), solver_seconds(on)
    rows = []
    print(f"case {a.case}, t = {off['steps']['simulated_time']:.6g} s, runs in {root}")
    print("| subdomain | particles | steps off | steps on | level on (min/mean/max) | wall off (s) | wall on (s) |")
    print("|---|---|---|---|---|---|---|")
    for s0, s1 in zip(so, sn):
        lv = s1["level"]
        print(f"| {s0['index']} | {s0['particles']} | {s0['local_steps']} | {s1['local_steps']} | "
              f"{lv['min']}/{lv['mean']:.2f}/{lv['max']} | {s0['wall_seconds']:.2f} | {s1['wall_seconds']:.2f} |")
        rows.append({"subdomain": s0["index"], "particles": s0["particles"], "steps_off": s0["local_steps"],
                     "steps_on": s1["local_steps"], "level_on": lv, "wall_off": s0["wall_seconds"],
                     "wall_on": s1["wall_seconds"]})
    res = {"case": a.case, "sync_timing": a.sync_timing, "n_step_off": nstep["off"], "n_step_on": nstep["on"],
           "wall_off": w_off, "wall_on": w_on, "vr_off": vr_off, "vr_on": on["wall_seconds"]["per_phase"].get("VR", 0.0),
           "measured": w_off / w_on, "theoretical": nstep["off"] / nstep["on"], "achievable": achievable,
           "subdomains": rows}
    print(f"N_step off {nstep['off']:.1f}, on {nstep['on']:.1f}; solver wall off {w_off:.2f} s, on {w_on:.2f} s "
          f"(VR {res['vr_off']:.2f} / {res['vr_on']:.2f} s)")
    print(f"speed-up measured {res['measured']:.3f}, theoretical {res['theoretical']:.3f}, achievable "
          f"{achievable:.3f}; measured / achievable {res['measured'] / achievable:.3f}, measured / theoretical "
          f"{res['measured'] / res['theoretical']:.3f}")
    if a.uniform:
        uni = run(a.vrsph, a.uniform, os.path.join(root, "uniform"), "off", a.timemax, a.threads, a.gpu,
                  a.sync_timing)
        w_uni = solver_seconds(uni)
        su = subdomains(uni)[0]
        work = {k: sum(s["particles"] * s["local_steps"] for s in v) for k, v in (("off", so), ("on", sn))}
        uni_work = su["particles"] * su["local_steps"]
        res["uniform"] = {"case": a.uniform, "particles": su["particles"], "steps": su["local_steps"], "wall": w_uni,
                          "against_off": w_uni / w_off, "against_on": w_uni / w_on,
                          "ideal_off": uni_work / work["off"], "ideal_on": uni_work / work["on"]}
        u = res["uniform"]
        print(f"uniform {a.uniform}: {su['particles']} particles, {su['local_steps']} steps, solver wall {w_uni:.2f} s; "
              f"VRes against it: LTS off {u['against_off']:.2f}x (ideal {u['ideal_off']:.2f}x), LTS on "
              f"{u['against_on']:.2f}x (ideal {u['ideal_on']:.2f}x)")
    if a.json:
        with open(a.json, "w") as f:
            json.dump(res, f, indent=1)


if __name__ == "__main__":
    main()
