#!/usr/bin/env python3
"""The stability stress suite (docs/results/stability.md): cases run where SPH codes usually fail,
each of which must either reach its end within stated bounds or stop with exit code 3 and a
diagnosis; never NaN output, never a hang.

Groups (each run is a modified copy of an example, run with `vrsph run`):
  cfl      the VRes dam break (examples/vres2d/vres_dambreak2d.xml at root dp 0.02, box 0.01,
           walls thickened to a kernel support) to t = 0.5 s through the impact, CFL 0.1 .. 0.5,
           uniform stepping and LTS with both level rules; the reduced cylinder
           (examples/cylinder2d/cylinder2d_ci.xml) to --cyl-time, CFL 0.1 .. 0.5
  c0       the same at CFL 0.2 with c0 = 10 .. 40 U (dam break: U = sqrt(g H), DualSPHysics's
           coefsound; cylinder: U = 1, speedsound = c0)
  jitter   disordered starts (`vrsph run --jitter`, 0.1 .. 0.3 dp) of the dam break (uniform and
           LTS round) and of Taylor-Green 2D (examples/taylorgreen2d) to t = 1
  edge     past those ranges, to find the first failure: the dam break at CFL 0.6 .. 1.0, c0 = 3
           and 5 sqrt(g H), jitter 0.4 and 0.5 dp; the cylinder at CFL 0.8 and c0 = 5 U (not in the
           default --groups)
  cfl-vres, c0-vres
           the 3-level cylinder (examples/cylinder2d/make_case.py --ddx 5 with the boxes of
           cylinder2d_vres3_re100.xml: finest D/dx 20, 37,000 particles) to --cyl-time, LTS with
           both level rules at CFL 0.1 .. 0.5 and uniform stepping at 0.2, and LTS round at CFL 0.2
           with c0 = 10 .. 40 U (not in the default --groups: about 4 minutes of CPU per simulated
           second; on a GPU, --cyl-time 60 takes about a minute a run)
  long     examples/hydrostatic2d for --long-steps global steps (1e5 in the small set, 1e6 in the
           full), and in the full set the VRes still tank (examples/vres2d/vres_tank2d.xml) as long
Bounds for a run that ends: exit code 0, no nan or inf in diagnostics.csv, at most --max-excluded
of the fluid excluded (set as the case's PartsOutMax, so that a run past it stops with exit code 3),
the fluid mass (VRes: buffers excluded, run.json fluid_mass) within
--max-mass-drift. A run that stops unstable must exit 3 with run.json status "unstable" and a
diagnosis; a run past --timeout wall seconds counts as a hang. Each run writes stress.json in its
folder; the suite writes stress.json (all rows) and stress.md (the tables) under --out.
A run longer than one sitting (the GPU machine's 10-minute commands): --wall-limit S stops each run
with a checkpoint after S wall seconds (exit code 5, verdict "stopped at the wall limit"); the same
command again, with the same --out, continues every run so stopped from its checkpoint (`vrsph run
--restart`) to the end time it was given, adding up its wall time.

A cylinder run that survives past --stats-from + 10 (the wake sheds from about t = 25) also gets its
force statistics over t >= --stats-from from `vrsph-post forces` (Cd mean, Cl rms, St by the PSD peak
and by zero crossings) in its row, a second table, and with --plot a PNG of Cd and St against CFL
and c0. --report rebuilds the tables and the plot from the runs' folders under --out without
running anything (e.g. on a machine with matplotlib, from runs brought back from the GPU machine).

Usage: bench/stress/run-stress.py [--set small|full] [--groups cfl,c0,jitter,long] [--only TEXT]
       [--jobs N] [--gpu] [--vrsph build/vrsph] [--out out/stress] [--timeout 3600] [--cyl-time 6] [--long-steps N]
       [--wall-limit S] [--stats-from 30] [--vrsph-post PATH] [--plot FILE.png] [--report]
"""
import argparse
import concurrent.futures
import csv
import json
import os
import subprocess
import sys
import time
import xml.etree.ElementTree as ET

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(ROOT, "bench"))
from caseedit import set_param  # noqa: E402
DAMBREAK = "examples/vres2d/vres_dambreak2d.xml"
CYLINDER = "examples/cylinder2d/cylinder2d_ci.xml"
TAYLOR_GREEN = "examples/taylorgreen2d/taylorgreen2d.xml"
HYDROSTATIC = "examples/hydrostatic2d/hydrostatic2d.xml"
VRES_TANK = "examples/vres2d/vres_tank2d.xml"


def set_constant(root, name, value, only_if_present=False, **extra):
    c = root.find(f"casedef/constantsdef/{name}")
    if c is None:
        if only_if_present:
            return
        c = ET.SubElement(root.find("casedef/constantsdef"), name)
    c.set("value", str(value))
    for k, v in extra.items():
        c.set(k, v)


def coarsen_dambreak(root, dp):
    """The VRes dam break at root dp `dp` (the example's 0.01): the walls (0.04 m, a kernel support
    at 0.01) thickened outwards in proportion, as tests/VresDamBreakRun.h does."""
    definition = root.find("casedef/geometry/definition")
    extra = 0.04 * (dp / float(definition.get("dp")) - 1)
    definition.set("dp", str(dp))
    for box in root.iter("drawbox"):
        p, s = box.find("point"), box.find("size")
        if p is None or s is None:
            continue
        px, pz, sx, sz = (float(p.get("x")), float(p.get("z")), float(s.get("x")), float(s.get("z")))
        if px < -0.03:
            px, sx = px - extra, sx + (extra if sx < 0.05 else 2 * extra)
        if pz < -0.03:
            pz, sz = pz - extra, sz + extra
        if px > 0.99:
            sx += extra
        p.set("x", f"{px:.6g}"), p.set("z", f"{pz:.6g}"), s.set("x", f"{sx:.6g}"), s.set("z", f"{sz:.6g}")


def set_lts(root, rule):
    ex = root.find("execution")
    lts = ex.find("lts")
    if lts is None:
        lts = ET.SubElement(ex, "lts")
    lts.set("active", "true")  # --lts on|off decides per run
    lts.set("levelrule", rule)


class Run:
    def __init__(self, group, name, case, timemax, edits, lts=None, jitter=0.0, steps=0, params=None):
        self.group, self.name, self.case, self.timemax = group, name, case, timemax
        self.edits, self.lts, self.jitter, self.steps = edits, lts, jitter, steps
        self.params = params or {}


def dambreak_runs(group, cfls, coefsounds, rules, jitters=(0.0,)):
    runs = []
    for cfl in cfls:
        for cs in coefsounds:
            for rule in rules:
                for jit in jitters:
                    def edits(root, cfl=cfl, cs=cs, rule=rule):
                        coarsen_dambreak(root, 0.02)
                        set_param(root, "CFLnumber", cfl)
                        set_constant(root, "cflnumber", cfl, only_if_present=True)
                        set_constant(root, "coefsound", cs)
                        set_param(root, "TimeOut", 0.05)
                        set_lts(root, "round" if rule == "off" else rule)
                    name = f"dambreak_cfl{cfl:g}_c{cs:g}_{rule}" + (f"_jit{jit:g}" if jit else "")
                    runs.append(Run(group, name, DAMBREAK, 0.5, edits, lts="off" if rule == "off" else "on",
                                    jitter=jit, params={"case": "VRes dam break 0.02/0.01", "cfl": cfl,
                                                        "c0": f"{cs:g} sqrt(gH)", "stepping": rule,
                                                        "jitter": jit}))
    return runs


def set_cylinder_step(root, cfl, c0):
    """A cylinder case's CFL number and speed of sound (c0 in units of U = 1), a snapshot per unit time."""
    set_param(root, "CFLnumber", cfl)
    set_constant(root, "cflnumber", cfl, only_if_present=True)
    set_constant(root, "speedsound", c0, auto="false")
    set_param(root, "TimeOut", 1)


def cylinder_runs(group, cfls, c0s, t_end):
    runs = []
    for cfl in cfls:
        for c0 in c0s:
            def edits(root, cfl=cfl, c0=c0):
                set_cylinder_step(root, cfl, c0)
            runs.append(Run(group, f"cylinder_cfl{cfl:g}_c{c0:g}", CYLINDER, t_end, edits,
                            params={"case": "reduced cylinder D/dx 10", "cfl": cfl, "c0": f"{c0:g} U",
                                    "stepping": "uniform", "jitter": 0.0}))
    return runs


def vres_cylinder_case(a):
    """The 3-level cylinder at root D/dx 5 (finest 20), written once under --out."""
    path = os.path.abspath(os.path.join(a.out, "cylinder3lv_root5.xml"))
    if not os.path.exists(path):
        os.makedirs(a.out, exist_ok=True)
        with open(path, "w") as f:
            subprocess.run([sys.executable, os.path.join(ROOT, "examples/cylinder2d/make_case.py"), "--ddx", "5",
                            "--vres=-3:10:3", "--vres=-1.5:4:1.5"], stdout=f, check=True)
    return path


def vres_cylinder_runs(a, group, cfls, c0s, rules, t_end):
    runs = []
    for cfl in cfls:
        for c0 in c0s:
            for rule in rules:
                def edits(root, cfl=cfl, c0=c0, rule=rule):
                    set_cylinder_step(root, cfl, c0)
                    set_lts(root, "round" if rule == "off" else rule)
                runs.append(Run(group, f"cylinder3lv_cfl{cfl:g}_c{c0:g}_{rule}", vres_cylinder_case(a), t_end, edits,
                                lts="off" if rule == "off" else "on",
                                params={"case": "3-level cylinder D/dx 5-20", "cfl": cfl, "c0": f"{c0:g} U",
                                        "stepping": rule, "jitter": 0.0}))
    return runs


def plan(a):
    runs = []
    cfls = [0.1, 0.2, 0.3, 0.4, 0.5]
    groups = a.groups.split(",")
    if "cfl" in groups:
        runs += dambreak_runs("cfl", cfls, [20], ["off", "floor", "round"])
        runs += cylinder_runs("cfl", cfls, [15], a.cyl_time)
    if "c0" in groups:
        runs += dambreak_runs("c0", [0.2], [10, 30, 40], ["off", "floor", "round"])
        runs += cylinder_runs("c0", [0.2], [10, 20, 30, 40], a.cyl_time)
    if "cfl-vres" in groups:
        runs += vres_cylinder_runs(a, "cfl-vres", [0.2], [15], ["off"], a.cyl_time)
        runs += vres_cylinder_runs(a, "cfl-vres", cfls, [15], ["floor", "round"], a.cyl_time)
    if "c0-vres" in groups:
        runs += vres_cylinder_runs(a, "c0-vres", [0.2], [10, 20, 30, 40], ["round"], a.cyl_time)
    if "jitter" in groups:
        jit = [0.1, 0.2, 0.3]
        runs += dambreak_runs("jitter", [0.2], [20], ["off", "round"], jit)
        for j in jit:
            def edits(root):
                set_param(root, "TimeOut", 0.1)
            runs.append(Run("jitter", f"taylorgreen_jit{j:g}", TAYLOR_GREEN, 1.0, edits, jitter=j,
                            params={"case": "Taylor-Green 2D", "cfl": 0.2, "c0": "case", "stepping": "uniform",
                                    "jitter": j}))
    if "edge" in groups:  # past the asked ranges, to find where a run first fails
        runs += dambreak_runs("edge", [0.6, 0.8, 1.0], [20], ["off", "round"])
        runs += dambreak_runs("edge", [0.2], [3, 5], ["off", "round"])
        runs += dambreak_runs("edge", [0.2], [20], ["off", "round"], [0.4, 0.5])
        runs += cylinder_runs("edge", [0.8], [15], a.cyl_time)
        runs += cylinder_runs("edge", [0.2], [5], a.cyl_time)
    if "long" in groups:
        steps = a.long_steps or (1000000 if a.set == "full" else 100000)
        def edits(root):
            set_param(root, "TimeOut", 10)
        runs.append(Run("long", f"hydrostatic_{steps:g}steps", HYDROSTATIC, None, edits, steps=steps,
                        params={"case": "still tank (hydrostatic2d)", "cfl": 0.2, "c0": "case",
                                "stepping": "uniform", "jitter": 0.0}))
        if a.set == "full":
            def edits_tank(root):
                set_param(root, "TimeOut", 10)
            runs.append(Run("long", f"vrestank_{steps:g}steps", VRES_TANK, None, edits_tank, steps=steps,
                            params={"case": "VRes still tank", "cfl": 0.2, "c0": "case", "stepping": "uniform",
                                    "jitter": 0.0}))
    return runs


WALL_LIMIT = "stopped at the wall limit (the same command again continues it)"


def vrsph(a, case, out, timemax, lts=None, jitter=0.0, timeout=None, restart=False):
    cmd = [a.vrsph, "run", case, "-o", out, "-q", "--threads", str(a.threads)]
    if restart:
        cmd += ["--restart", out]
    elif jitter:
        cmd += ["--jitter", str(jitter)]
    if a.wall_limit:
        cmd += ["--wall-limit", repr(a.wall_limit)]
    if timemax is not None:
        cmd += ["--timemax", repr(timemax)]
    if lts:
        cmd += ["--lts", lts]
    if a.gpu:
        cmd += ["--gpu"]
    t0 = time.time()
    try:
        p = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True, timeout=timeout)
        return p.returncode, p.stderr, time.time() - t0
    except subprocess.TimeoutExpired:
        return None, "", time.time() - t0


def finite_diagnostics(out):
    path = os.path.join(out, "diagnostics.csv")
    if not os.path.exists(path):
        return True, 0
    rows = 0
    with open(path, newline="") as f:
        for r in csv.DictReader(f):
            rows += 1
            for k, v in r.items():
                if k and v and v.strip().lower() in ("nan", "-nan", "inf", "-inf"):
                    return False, rows
    return True, rows


def execute(a, r):
    out = os.path.join(a.out, r.name)
    os.makedirs(out, exist_ok=True)
    tree = ET.parse(os.path.join(ROOT, r.case))
    r.edits(tree.getroot())
    # The exclusion bound is the run's own stop criterion (DualSPHysics's PartsOutMax): past it
    # the run stops with exit code 3 and its diagnosis instead of ending out of bounds.
    set_param(tree.getroot(), "PartsOutMax", a.max_excluded)
    case = os.path.join(a.out, r.name + ".xml")
    tree.write(case)
    timemax = r.timemax
    earlier = {}
    if os.path.exists(os.path.join(out, "stress.json")):
        with open(os.path.join(out, "stress.json")) as f:
            earlier = json.load(f)
    resume = earlier.get("verdict") == WALL_LIMIT and os.path.exists(os.path.join(out, "checkpoint.vrc"))
    if resume:  # continue it to the end time it was given
        timemax = earlier["timemax"]
    elif r.steps:  # a global-step target: the mean dt of a short run sets the end time
        rc, err, _ = vrsph(a, case, out + "_dt", 0.02)
        with open(os.path.join(out + "_dt", "run.json")) as f:
            timemax = r.steps * json.load(f)["dt"]["mean"] * 1.005
    rc, err, wall = vrsph(a, case, out, timemax, r.lts, r.jitter, a.timeout, restart=resume)
    wall += earlier.get("wall", 0.0) if resume else 0.0
    row = dict(r.params, group=r.group, name=r.name, exit=rc, wall=wall, sittings=earlier.get("sittings", 1) + 1
               if resume else 1)
    j = {}
    if os.path.exists(os.path.join(out, "run.json")):
        with open(os.path.join(out, "run.json")) as f:
            j = json.load(f)
    finite, diag_rows = finite_diagnostics(out)
    fluid0 = j.get("particles", {}).get("initial_fluid", 0)
    excluded = j.get("excluded", {}).get("total", 0)
    drift = j.get("fluid_mass", {}).get("relative_drift", 0.0)
    row.update(status=j.get("status", "no run.json"), diagnosis=j.get("diagnosis", "") or err.strip()[-300:],
               time=j.get("steps", {}).get("simulated_time", 0.0), global_steps=j.get("steps", {}).get("global", 0),
               repeats=j.get("lts", {}).get("repeated_global_steps", 0), excluded=excluded,
               excluded_share=excluded / fluid0 if fluid0 else 0.0, mass_drift=drift, finite=finite,
               dtmin_hits=j.get("dt", {}).get("dtmin_hits", 0), timemax=timemax)
    if rc is None:
        verdict = "hang (killed at the timeout)"
    elif rc == 0:
        bad = []
        if not finite:
            bad.append("nan/inf in diagnostics.csv")
        if row["excluded_share"] > a.max_excluded:
            bad.append(f"excluded {100 * row['excluded_share']:.2f}%")
        if abs(drift) > a.max_mass_drift:
            bad.append(f"mass drift {100 * drift:+.2f}%")
        verdict = "survived" if not bad else "out of bounds: " + ", ".join(bad)
    elif rc == 5:
        verdict = WALL_LIMIT
    elif rc == 3:
        ok = j.get("status") == "unstable" and bool(j.get("diagnosis")) and finite
        verdict = "stopped unstable (exit 3)" if ok else "exit 3 without its diagnosis"
    else:
        verdict = f"FAILED: exit {rc}"
    row["verdict"] = verdict
    with open(os.path.join(out, "stress.json"), "w") as f:
        json.dump(row, f, indent=1)
    return row


def force_stats(a, r):
    """Cd, Cl and St of a cylinder run that reached the shedding, from vrsph-post forces (the one
    implementation of the Welch PSD and the peak refinement); {} where there is nothing to take."""
    out = os.path.join(a.out, r["name"])
    forces = os.path.join(out, "forces.csv")
    if (not r["name"].startswith("cylinder") or r["verdict"] != "survived" or r["time"] < a.stats_from + 10
            or not os.path.exists(forces) or not os.path.exists(a.vrsph_post)):
        return {}
    js = os.path.join(out, "forces_stats.json")
    p = subprocess.run([a.vrsph_post, "forces", forces, "--from", repr(a.stats_from), "--length", "1",
                        "--velocity", "1", "--json", js], stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                       text=True)
    if p.returncode != 0:
        return {"stats_error": p.stderr.strip()[-200:]}
    with open(js) as f:
        j = json.load(f)
    return {"cd_mean": j["cd_mean"], "cl_rms": j["cl_rms"], "cl_amplitude": j["cl_amplitude"], "st": j["st"],
            "st_zero_crossings": j["zero_crossings"]["st"], "stats_from": a.stats_from}


def stats_table(rows):
    rows = [r for r in rows if "cd_mean" in r]
    if not rows:
        return ""
    lines = ["", f"Force statistics over t >= {rows[0]['stats_from']:g} of the cylinder runs through the shedding:", "",
             "| group | CFL | c0 | global steps | Cd mean | Cl rms | Cl amplitude | St (PSD) | St (zero crossings) |",
             "|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        lines.append(f"| {r['group']} | {r['cfl']:g} | {r['c0']} | {r['global_steps']} | {r['cd_mean']:.4f} | "
                     f"{r['cl_rms']:.3f} | {r['cl_amplitude']:.3f} | {r['st']:.4f} | {r['st_zero_crossings']:.4f} |")
    return "\n".join(lines) + "\n"


def plot(rows, path):
    """Cd and St of the cylinder runs against CFL (the cfl group) and c0 (the c0 group)."""
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("--plot: matplotlib is missing (use /usr/bin/python3); no plot", file=sys.stderr)
        return
    cyl = [r for r in rows if "cd_mean" in r]
    if not cyl:
        print("--plot: no cylinder run with force statistics; no plot", file=sys.stderr)
        return
    fig, ax = plt.subplots(2, 2, figsize=(10, 7), sharey="row")
    colour = {k: f"C{i}" for i, k in enumerate(sorted({(r["case"], r["stepping"]) for r in cyl}))}
    for col, (param, label) in enumerate([("cfl", "CFL number (c0 = 15 U)"), ("c0", "c0 / U (CFL 0.2)")]):
        # A curve per case and stepping; each panel takes the runs at the other panel's setting too.
        curves = {}
        for r in cyl:
            at = r["c0"] == "15 U" if param == "cfl" else r["cfl"] == 0.2
            if at and r["group"].split("-")[0] in ("cfl", "c0"):
                curves.setdefault((r["case"], r["stepping"]), {})[float(str(r[param]).split()[0])] = r
        for (case, stepping), pts in sorted(curves.items()):
            if len(pts) < 2:
                continue
            x = sorted(pts)
            tag = case + ("" if stepping == "uniform" else f", {stepping}")
            c = colour[(case, stepping)]
            ax[0][col].plot(x, [pts[v]["cd_mean"] for v in x], "o-", label=tag, color=c)
            ax[1][col].plot(x, [pts[v]["st"] for v in x], "o-", label=tag + " (PSD)", color=c)
            ax[1][col].plot(x, [pts[v]["st_zero_crossings"] for v in x], "s:", alpha=0.6, color=c)
        ax[1][col].set_xlabel(label)
    ax[0][0].set_ylabel("Cd mean")
    ax[1][0].set_ylabel("St (PSD peak; dotted: zero crossings)")
    ax[0][0].legend(fontsize=8)
    fig.suptitle(f"The cylinder at Re = 100 through its shedding (t >= {cyl[0]['stats_from']:g})")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    print(f"wrote {path}", file=sys.stderr)


def table(rows):
    lines = ["| group | case | CFL | c0 | stepping | jitter (dp) | verdict | t reached | global steps | LTS repeats | "
             "excluded | mass drift | dt floor hits | wall (s) |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        lines.append(f"| {r['group']} | {r['case']} | {r['cfl']:g} | {r['c0']} | {r['stepping']} | {r['jitter']:g} | "
                     f"{r['verdict']} | {r['time']:.4g} | {r['global_steps']} | {r['repeats']} | {r['excluded']} | "
                     f"{100 * r['mass_drift']:+.3f}% | {r['dtmin_hits']} | {r['wall']:.0f} |")
    first = {}
    for r in rows:
        if r["verdict"] != "survived":
            key = (r["group"], r["case"])
            first.setdefault(key, r)
    lines.append("")
    if first:
        lines.append("First run per group and case that did not survive, and what it said:")
        lines.append("")
        for (g, c), r in first.items():
            lines.append(f"- {g}, {c}, {r['name']}: {r['verdict']}; {r['diagnosis'] or '(no diagnosis)'}")
    else:
        lines.append("Every run survived within its bounds.")
    return "\n".join(lines) + "\n"


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--set", choices=["small", "full"], default="small")
    ap.add_argument("--groups", default="cfl,c0,jitter,long")
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    ap.add_argument("--threads", type=int, default=1, help="OpenMP threads per run")
    ap.add_argument("--vrsph", default=os.path.join(ROOT, "build", "vrsph"))
    ap.add_argument("--out", default="out/stress")
    ap.add_argument("--timeout", type=float, default=3600, help="wall seconds before a run counts as a hang")
    ap.add_argument("--cyl-time", type=float, default=6.0, help="simulated time of the cylinder runs")
    ap.add_argument("--long-steps", type=int, default=0, help="global steps of the long runs (default by --set)")
    ap.add_argument("--gpu", action="store_true", help="run on the CUDA backend (vrsph run --gpu)")
    ap.add_argument("--only", default="",
                    help="run only the runs whose name contains this text (or one of these, comma-separated)")
    ap.add_argument("--max-excluded", type=float, default=0.01)
    ap.add_argument("--max-mass-drift", type=float, default=0.03)
    ap.add_argument("--wall-limit", type=float, default=0,
                    help="stop each run with a checkpoint after this many wall seconds; run again to continue")
    ap.add_argument("--stats-from", type=float, default=30.0, help="start of the cylinder's force statistics")
    ap.add_argument("--vrsph-post", default="", help="vrsph-post (default: postprocessing/ beside --vrsph)")
    ap.add_argument("--plot", default="", help="PNG of the cylinder runs' Cd and St against CFL and c0")
    ap.add_argument("--report", action="store_true",
                    help="rebuild the tables (and --plot) from the runs under --out; run nothing")
    a = ap.parse_args()
    a.vrsph_post = a.vrsph_post or os.path.join(os.path.dirname(os.path.abspath(a.vrsph)), "postprocessing",
                                                "vrsph-post")
    if not a.report and not os.path.exists(a.vrsph):
        sys.exit(f"{a.vrsph}: no vrsph program (build it, or give --vrsph)")
    os.makedirs(a.out, exist_ok=True)
    runs = [r for r in plan(a) if any(o in r.name for o in a.only.split(","))]
    rows = [None] * len(runs)
    if a.report:
        for k, r in enumerate(runs):
            try:
                with open(os.path.join(a.out, r.name, "stress.json")) as f:
                    rows[k] = json.load(f)
            except OSError as e:
                sys.exit(f"--report: {r.name} has not run under {a.out} ({e.strerror})")
        return report(a, rows)
    print(f"{len(runs)} runs, {a.jobs} at a time", file=sys.stderr)
    with concurrent.futures.ThreadPoolExecutor(max_workers=a.jobs) as pool:
        futures = {pool.submit(execute, a, r): k for k, r in enumerate(runs)}
        for fut in concurrent.futures.as_completed(futures):
            k = futures[fut]
            rows[k] = fut.result()
            r = rows[k]
            print(f"{r['name']}: {r['verdict']} (t = {r['time']:.4g}, {r['global_steps']} steps, {r['wall']:.0f} s)",
                  file=sys.stderr)
    return report(a, rows)


def report(a, rows):
    for r in rows:
        r.update(force_stats(a, r))
    with open(os.path.join(a.out, "stress.json"), "w") as f:
        json.dump(rows, f, indent=1)
    if a.plot:
        plot(rows, a.plot)
    md = table(rows) + stats_table(rows)
    with open(os.path.join(a.out, "stress.md"), "w") as f:
        f.write(md)
    print(md)
    failed = [r for r in rows if r["verdict"].startswith(("FAILED", "hang", "exit 3 without", "out of bounds"))]
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
