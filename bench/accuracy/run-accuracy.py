#!/usr/bin/env python3
"""Accuracy against cost (docs/results/accuracy-vs-cost.md): each case at three or more
resolutions, uniform and with variable resolution (VRes), with local time stepping off and on,
and for every run its error, wall time, particle-steps/s and peak memory; then error against
wall time, one curve per configuration, so that a user can pick the cheapest run for an error.

Cases (each run is a modified copy of an example, run with `vrsph run`):
  taylorgreen  examples/taylorgreen2d (Re = 100) to t = 0.5, nx particles per side; VRes: the box
               [0.3, 0.7]^2 at dpratio 2. Error: L1 of |u - u_exact| over sum |u_exact| at 17 x 17
               probe points inside the box at the end; the decay rate of the mode's amplitude
               there (sampled every 0.05) against 8 pi^2 / Re.
  poiseuille   examples/poiseuille2d start-up (L = 1 mm) to t = 0.05 s with mDBC no-slip walls at
               least 4 root dp thick, L/dp across; VRes: the box over the channel's height from
               x = 0.25 to 0.75 mm of a 1 mm period (the uniform runs: the same channel). Error: L2 of u_x
               against the series solution (Morris et al. 1997) at 40 probe points across the
               channel in the box's middle.
  dambreak     examples/vres2d/vres_dambreak2d (column 0.2 x 0.4 m, tank 1 m) to t = 0.5 s,
               root dp; VRes: its box from x = 0.4 m at dpratio 2; uniform runs: the case without
               the box. Errors against the finest uniform run of the set: the surge front (largest
               fluid x, diagnostics.csv) at t = 0.1 .. 0.3 s (rms) and the impulse of the impact
               pressure (a probe at (0.99, 0.03), every 1 ms, 0.38 - 0.5 s); and, for the record,
               the front against Martin & Moyce (1952) (rms of Z over their points with T <= 2.5):
               the experiment's front lags the inviscid one, so that is no error that converges.
  cylinder     examples/cylinder2d/make_case.py at Re = 100, D/dx of the root; VRes: boxes
               [-3, 10] x [-3, 3] and [-1.5, 4] x [-1.5, 1.5] D (finest D/dx = 4 root's). Errors:
               mean Cd and St (PSD of Cl) against the references' centre (Cd 1.35, St 0.1645;
               band 1.33-1.37, 0.160-0.166) over the window from --cyl-from to --cyl-time.
Configurations: uniform (--lts off), vres-lts-off, vres-lts-on (the same VRes case).
Convergence: for each curve with 3 or more resolutions, the order its three finest runs show,
n the resolution (~ 1/h): for an error against an exact solution (Taylor-Green, Poiseuille)
e ~ n^-p, the mean of the two log ratios; for a quantity (Cd, St, the front's x at 0.3 s, the
impulse) q = q* + C n^-p (Richardson against the curve's own finest run, since the references' own
spread hides an order measured against them).

Sets: smoke (one resolution each, about 30 s: CI's check of the pipeline), small (CPU, about 15
minutes on 2 cores: Taylor-Green, Poiseuille, dam break, coarse) and full (a GPU, or a long CPU
sitting: finer, and the cylinder).

Usage: bench/accuracy/run-accuracy.py [--set small|full] [--cases taylorgreen,poiseuille,...]
       [--configs uniform,vres-lts-off,vres-lts-on] [--vrsph build/vrsph] [--gpu] [--threads N]
       [--out out/accuracy] [--plot-only] [--reuse]
Writes OUT/CASE/CONFIG_RES/accuracy.json per run, OUT/accuracy.json (all), OUT/accuracy.md
(tables and orders) and OUT/CASE_error_vs_wall.png.
"""
import argparse
import json
import math
import os
import subprocess
import sys
import time
import xml.etree.ElementTree as ET

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(ROOT, "bench"))
from caseedit import front_series, read_rows, set_param, set_probes  # noqa: E402
CONFIGS = ["uniform", "vres-lts-off", "vres-lts-on"]

# Resolutions per case and configuration: Taylor-Green nx, Poiseuille L/dp, dam break 1/dp (root),
# cylinder D/dx (root). A VRes run's finest level is twice (cylinder: four times) its root's.
SETS = {
    # One resolution per configuration (about 30 s): CI's check of the pipeline, not of convergence.
    "smoke": {"taylorgreen": {"uniform": [25], "vres": [40]}, "poiseuille": {"uniform": [20], "vres": [30]},
              "dambreak": {"uniform": [50], "vres": [50]}},
    "small": {
        "taylorgreen": {"uniform": [25, 50, 100], "vres": [40, 50, 60]},
        "poiseuille": {"uniform": [20, 40, 80], "vres": [30, 40, 50]},
        "dambreak": {"uniform": [50, 100, 200], "vres": [50, 70, 100]},
    },
    "full": {
        "taylorgreen": {"uniform": [25, 50, 100, 200, 400], "vres": [40, 80, 160]},
        "poiseuille": {"uniform": [20, 40, 80, 160, 320], "vres": [40, 80, 160]},
        "dambreak": {"uniform": [50, 100, 200, 400], "vres": [50, 100, 200]},
        "cylinder": {"uniform": [10, 20, 40], "vres": [5, 7, 10]},
    },
}


def add_box(root, dpratio, point, end):
    casedef = root.find("casedef")
    for old in casedef.findall("vres"):
        casedef.remove(old)
    v = ET.SubElement(casedef, "vres")
    b = ET.SubElement(v, "bufferbox")
    ET.SubElement(b, "dpratio", {"v": str(dpratio)})
    ET.SubElement(b, "point", {"x": repr(point[0]), "y": "0", "z": repr(point[1])})
    ET.SubElement(b, "endpoint", {"x": repr(end[0]), "y": "0", "z": repr(end[1])})


def drawboxes(root):
    return root.findall("casedef/geometry/commands/mainlist/drawbox")


def set_xz(el, x, z):
    el.set("x", repr(x))
    el.set("z", repr(z))


def probe_samples(out):
    """time -> list of (x, z, vx, vz, p) in file order."""
    by_t = {}
    for r in read_rows(os.path.join(out, "probes.csv")):
        by_t.setdefault(float(r["time"]), []).append(
            (float(r["x"]), float(r["z"]), float(r["vx"]), float(r["vz"]), float(r["p"])))
    return dict(sorted(by_t.items()))


def slope(xs, ys):
    n = len(xs)
    mx, my = sum(xs) / n, sum(ys) / n
    return sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sum((x - mx) ** 2 for x in xs)


# ---------------------------------------------------------------------------------------------
class TaylorGreen:
    xml = "examples/taylorgreen2d/taylorgreen2d.xml"
    t_end = 0.5
    jitter = 1e-7  # the perfect lattice keeps a symmetry any rounding ends (tests/test_physics_vres_taylor_green.cpp)
    primary = "l1"
    kind = "exact"  # errors against an exact solution
    unit = "nx"

    def write(self, res, vres, path):
        tree = ET.parse(os.path.join(ROOT, self.xml))
        root = tree.getroot()
        dp = 1.0 / res
        root.find("casedef/geometry/definition").set("dp", repr(dp))
        for b in drawboxes(root):
            b.find("size").set("x", repr(1 - dp))
            b.find("size").set("z", repr(1 - dp))
        set_param(root, "TimeMax", self.t_end)
        set_param(root, "TimeOut", self.t_end)
        lines = [("line", {"name": f"row{k}", "x1": 0.31, "y1": 0.0, "z1": 0.31 + 0.38 * k / 16, "x2": 0.69,
                           "y2": 0.0, "z2": 0.31 + 0.38 * k / 16, "points": "17"}) for k in range(17)]
        set_probes(root, 0.05, lines)
        if vres:
            add_box(root, 2, (0.3, 0.3), (0.7, 0.7))
        tree.write(path)

    def errors(self, out):
        samples = probe_samples(out)
        b = 8 * math.pi ** 2 / 100
        ts, logs = [], []
        l1 = float("nan")
        for t, pts in samples.items():
            amp = math.exp(-b * t)
            num = den = err = ref = 0.0
            for x, z, vx, vz, _ in pts:
                mu, mw = -math.cos(2 * math.pi * x) * math.sin(2 * math.pi * z), math.sin(2 * math.pi * x) * math.cos(2 * math.pi * z)
                num += vx * mu + vz * mw
                den += mu * mu + mw * mw
                err += math.hypot(vx - amp * mu, vz - amp * mw)
                ref += amp * math.hypot(mu, mw)
            if den > 0 and num > 0:
                ts.append(t)
                logs.append(math.log(num / den))
            l1 = err / ref if ref > 0 else float("nan")
        rate = -slope(ts, logs) if len(ts) > 2 else float("nan")
        return {"l1": l1, "decay_rate": rate, "decay_error": abs(rate - b) / b}


class Poiseuille:
    xml = "examples/poiseuille2d/poiseuille2d.xml"
    t_end = 0.05
    jitter = 0.0
    primary = "l2"
    kind = "exact"
    unit = "L/dp"
    F, NU, L = 1e-4, 1e-6, 1e-3

    def write(self, res, vres, path):
        tree = ET.parse(os.path.join(ROOT, self.xml))
        root = tree.getroot()
        L = self.L
        dp = L / res
        length = 1e-3  # the same channel for every run, so that the wall times compare
        # mDBC walls of a whole number of dp, at least 4 root dp and the example's 3 layers + 1 of L/40.
        layers = max(4, math.ceil(1e-4 / dp - 1e-9))
        wall = layers * dp
        d = root.find("casedef/geometry/definition")
        d.set("dp", repr(dp))
        set_xz(d.find("pointmin"), 0.0, -wall - dp / 2)
        set_xz(d.find("pointmax"), length - dp, L + wall + dp / 2)
        fluid, bottom, top = drawboxes(root)
        for b, z0, h in ((fluid, 0.0, L), (bottom, -wall, wall), (top, L, wall)):
            set_xz(b.find("point"), 0.0, z0)
            set_xz(b.find("size"), length, h)
        set_param(root, "Boundary", 2)
        set_param(root, "SlipMode", 2)
        set_param(root, "WallNoSlip", 0)
        set_param(root, "TimeMax", self.t_end)
        set_param(root, "TimeOut", self.t_end)
        x = 0.5e-3
        set_probes(root, self.t_end, [("line", {"name": "across", "x1": x, "y1": 0.0, "z1": L / 80, "x2": x,
                                                "y2": 0.0, "z2": L - L / 80, "points": "40"})])
        if vres:
            add_box(root, 2, (0.25e-3, 0.0), (0.75e-3, L))
        tree.write(path)

    def exact(self, z, t):
        F, nu, L = self.F, self.NU, self.L
        u = F / (2 * nu) * z * (L - z)
        for n in range(200):
            k = 2 * n + 1
            u -= 4 * F * L * L / (nu * math.pi ** 3 * k ** 3) * math.sin(k * math.pi * z / L) * math.exp(
                -k * k * math.pi ** 2 * nu * t / (L * L))
        return u

    def errors(self, out):
        samples = probe_samples(out)
        t, pts = list(samples.items())[-1]
        num = den = 0.0
        for _, z, vx, _, _ in pts:
            ue = self.exact(z, t)
            num += (vx - ue) ** 2
            den += ue * ue
        return {"l2": math.sqrt(num / den), "time": t}


class DamBreak:
    xml = "examples/vres2d/vres_dambreak2d.xml"
    t_end = 0.5
    jitter = 0.0
    primary = "front_error"
    kind = "quantity"  # errors against the finest uniform run; Richardson on the front and impulse
    FRONT_TIMES = [0.1, 0.15, 0.2, 0.25, 0.3]  # s, before the impact (0.38 s)
    unit = "1/dp"
    MARTIN_MOYCE = [(0.832, 1.217), (1.219, 1.474), (1.997, 2.292)]  # T <= 2.5: before the wall at Z = 5
    a, g = 0.2, 9.81

    def write(self, res, vres, path):
        tree = ET.parse(os.path.join(ROOT, self.xml))
        root = tree.getroot()
        dp = 1.0 / res
        wall = max(0.04, 4 * dp)  # a kernel support at the root's dp (mDBC needs it)
        root.find("casedef/geometry/definition").set("dp", repr(dp))
        _, left, right, bottom = drawboxes(root)
        set_xz(left.find("point"), -wall, -wall)
        set_xz(left.find("size"), wall, 0.6 + wall)
        set_xz(right.find("point"), 1.0, -wall)
        set_xz(right.find("size"), wall, 0.6 + wall)
        set_xz(bottom.find("point"), -wall, -wall)
        set_xz(bottom.find("size"), 1.0 + 2 * wall, wall)
        d = root.find("casedef/geometry/definition")
        set_xz(d.find("pointmin"), -wall - 0.06, -wall - 0.16)
        set_xz(d.find("pointmax"), 1.0 + wall + 0.16, 0.7)
        if not vres:
            casedef = root.find("casedef")
            for v in casedef.findall("vres"):
                casedef.remove(v)
        set_param(root, "TimeMax", self.t_end)
        set_param(root, "TimeOut", 0.01)
        set_probes(root, 0.001, [("point", {"name": "wall", "x": 0.99, "y": 0.0, "z": 0.03})])
        tree.write(path)

    def errors(self, out):
        series = front_series(out)

        def front(t):
            for (t0, x0), (t1, x1) in zip(series, series[1:]):
                if t0 <= t <= t1:
                    return x0 + (x1 - x0) * (t - t0) / (t1 - t0)
            return float("nan")

        sq = sum(((front(T / math.sqrt(2 * self.g / self.a)) / self.a - Z) / Z) ** 2 for T, Z in self.MARTIN_MOYCE)
        ts, ps = [], []
        for t, pts in probe_samples(out).items():
            if not math.isnan(pts[0][4]):
                ts.append(t)
                ps.append(pts[0][4])
        impulse = sum(0.5 * (ps[k] + ps[k - 1]) * (ts[k] - ts[k - 1]) for k in range(1, len(ts))
                      if ts[k - 1] >= 0.38 and ts[k] <= 0.5)
        at = [front(t) for t in self.FRONT_TIMES]
        return {"front_mm": math.sqrt(sq / len(self.MARTIN_MOYCE)), "front_at": at, "front_x": at[-1],
                "impulse": impulse}

    @staticmethod
    def against(rows):
        """front_error (rms over FRONT_TIMES) and impulse_error against the finest uniform run."""
        uni = sorted((r for r in rows if r["config"] == "uniform" and "impulse" in r), key=lambda r: r["res"])
        if not uni:
            return None
        ref = uni[-1]
        for r in rows:
            if "impulse" not in r:
                continue
            r["impulse_error"] = abs(r["impulse"] - ref["impulse"]) / abs(ref["impulse"])
            d = [((x - y) / y) ** 2 for x, y in zip(r["front_at"], ref["front_at"])]
            r["front_error"] = math.sqrt(sum(d) / len(d))
        return ref


class Cylinder:
    script = "examples/cylinder2d/make_case.py"
    jitter = 0.0
    primary = "cd_error"
    kind = "quantity"
    unit = "D/dx"
    CD, ST = 1.35, 0.1645

    def __init__(self, t_end, t_from):
        self.t_end, self.t_from = t_end, t_from

    def write(self, res, vres, path):
        cmd = [sys.executable, os.path.join(ROOT, self.script), "--ddx", str(res), "--tmax", str(self.t_end),
               "--timeout", "5"]
        if vres:
            cmd += ["--vres=-3:10:3", "--vres=-1.5:4:1.5"]
        with open(path, "w") as f:
            subprocess.run(cmd, stdout=f, check=True)

    def errors(self, out, vrsph_post):
        p = subprocess.run([vrsph_post, "forces", os.path.join(out, "forces.csv"), "--from", str(self.t_from),
                            "--length", "1", "--velocity", "1"], capture_output=True, text=True)
        try:
            j = json.loads(p.stdout)
        except json.JSONDecodeError:
            return {"cd_error": float("nan"), "note": p.stderr.strip()[-200:]}
        cd, st = j.get("cd_mean", float("nan")), j.get("st", float("nan"))
        return {"cd": cd, "st": st, "cd_error": abs(cd - self.CD) / self.CD, "st_error": abs(st - self.ST) / self.ST}


# ---------------------------------------------------------------------------------------------
def run_one(a, case_name, case, config, res, outdir):
    vres = config != "uniform"
    name = f"{config}_{res:g}"
    out = os.path.join(outdir, case_name, name)
    os.makedirs(out, exist_ok=True)
    xml = os.path.join(outdir, case_name, name + ".xml")
    if a.reuse and os.path.exists(os.path.join(out, "accuracy.json")):
        with open(os.path.join(out, "accuracy.json")) as f:
            old = json.load(f)
        if old.get("status") == "done":  # the run as it was; its errors again from its output
            old.update(case.errors(out, a.vrsph_post) if isinstance(case, Cylinder) else case.errors(out))
            with open(os.path.join(out, "accuracy.json"), "w") as f:
                json.dump(old, f, indent=1)
            return old
    case.write(res, vres, xml)
    cmd = [a.vrsph, "run", xml, "-o", out, "-q", "--lts", "on" if config == "vres-lts-on" else "off"]
    if a.threads:
        cmd += ["--threads", str(a.threads)]
    if a.gpu:
        cmd += ["--gpu"]
    if case.jitter:
        cmd += ["--jitter", repr(case.jitter)]
    t0 = time.time()
    p = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    _, status, usage = os.wait4(p.pid, 0)  # the run's own peak resident set
    err = p.stderr.read()
    p.stderr.close()
    process_wall = time.time() - t0
    rc = os.waitstatus_to_exitcode(status)
    row = {"case": case_name, "config": config, "res": res, "unit": case.unit, "exit": rc,
           "process_wall": process_wall, "peak_rss_mb": usage.ru_maxrss / 1024.0,
           "backend": "gpu" if a.gpu else "cpu", "threads": a.threads}
    try:
        with open(os.path.join(out, "run.json")) as f:
            j = json.load(f)
        w = j["wall_seconds"]["per_phase"]
        row.update(status=j["status"], wall=sum(v for k, v in w.items() if k != "output"),
                   particles=j["particles"]["final_total"], global_steps=j["steps"]["global"],
                   local_steps=j["steps"]["per_subdomain"],
                   particle_steps_per_s=j["throughput"]["particle_steps_per_second"])
        row.update(case.errors(out, a.vrsph_post) if isinstance(case, Cylinder) else case.errors(out))
    except (OSError, KeyError, ValueError, IndexError, ZeroDivisionError) as e:
        row.update(status="failed", note=f"{type(e).__name__}: {e}; {err.strip()[-300:]}")
    with open(os.path.join(out, "accuracy.json"), "w") as f:
        json.dump(row, f, indent=1)
    return row


def finest_level(case_name, config, res):
    if config == "uniform":
        return res
    return res * (4 if case_name == "cylinder" else 2)


def observed_order(case, rows, key):
    """Order of the three finest runs of a curve (rows sorted by resolution n ~ 1/h): for an error
    against an exact solution e ~ n^-p, the mean of the two log ratios; for a quantity q = q* + C n^-p
    (Richardson), the p that gives (q1 - q2) / (q2 - q3) for the runs' resolutions."""
    pts = [(r["res"], r[key]) for r in rows if isinstance(r.get(key), (int, float)) and math.isfinite(r[key])]
    if len(pts) < 3:
        return None
    (n1, q1), (n2, q2), (n3, q3) = pts[-3:]
    try:
        if case.kind == "exact":
            return 0.5 * (math.log(q1 / q2) / math.log(n2 / n1) + math.log(q2 / q3) / math.log(n3 / n2))
        target = (q1 - q2) / (q2 - q3)
    except (ValueError, ZeroDivisionError):
        return None
    if target <= 0:
        return None  # not monotone: no order

    def f(p):
        return (n1 ** -p - n2 ** -p) / (n2 ** -p - n3 ** -p) - target

    lo, hi = 0.05, 8.0
    if f(lo) * f(hi) > 0:
        return None
    for _ in range(100):
        mid = 0.5 * (lo + hi)
        if f(lo) * f(mid) <= 0:
            hi = mid
        else:
            lo = mid
    return 0.5 * (lo + hi)


def report(a, cases, rows):
    lines = [f"Set `{a.set}`, backend {'GPU' if a.gpu else 'CPU'}"
             + (f", {a.threads} OpenMP threads" if a.threads else "") + ".", ""]
    plots = []
    by_case = {}
    for r in rows:
        by_case.setdefault(r["case"], []).append(r)
    for name, crow in by_case.items():
        case = cases[name]
        ref = DamBreak.against(crow) if name == "dambreak" else None
        keys = {"taylorgreen": ["l1", "decay_error"], "poiseuille": ["l2"],
                "dambreak": ["front_x", "front_error", "front_mm", "impulse", "impulse_error"],
                "cylinder": ["cd", "st", "cd_error", "st_error"]}[name]
        lines += [f"### {name}", "",
                  f"| configuration | {case.unit} (root) | finest {case.unit} | particles | steps (global; local) | "
                  f"solver wall (s) | particle-steps/s | peak RSS (MB) | " + " | ".join(keys) + " |",
                  "|---|---|---|---|---|---|---|---|" + "---|" * len(keys)]
        for config in CONFIGS:
            cr = sorted((r for r in crow if r["config"] == config), key=lambda r: r["res"])
            for r in cr:
                if r.get("status") in ("failed", None):
                    lines.append(f"| {config} | {r['res']:g} | | | | | | | failed: {r.get('note', '')} |")
                    continue
                vals = " | ".join(f"{r[k]:.4g}" if isinstance(r.get(k), (int, float)) else "-" for k in keys)
                local = ", ".join(str(s) for s in r["local_steps"])
                lines.append(f"| {config} | {r['res']:g} | {finest_level(name, config, r['res']):g} | {r['particles']} | "
                             f"{r['global_steps']}; {local} | {r['wall']:.2f} | {r['particle_steps_per_s']:.3g} | "
                             f"{r['peak_rss_mb']:.0f} | {vals} |")
        lines.append("")
        order_keys = {"taylorgreen": ["l1", "decay_error"], "poiseuille": ["l2"], "dambreak": ["front_x", "impulse"],
                      "cylinder": ["cd", "st"]}[name]
        for config in CONFIGS:
            cr = sorted((r for r in crow if r["config"] == config and r.get("status") == "done"), key=lambda r: r["res"])
            orders = []
            for k in dict.fromkeys(order_keys):
                p = observed_order(case, cr, k)
                if p is not None:
                    orders.append(f"{k} {p:.2f}")
            if orders:
                lines.append(f"- {config}: observed order (three finest runs) " + ", ".join(orders))
        if ref is not None:
            lines.append(f"- front_error, impulse_error: against the finest uniform run (1/dp {ref['res']:g}: impulse "
                         f"{ref['impulse']:.4g} Pa s, front at 0.3 s {ref['front_x']:.4g} m); front_mm: rms of Z "
                         "against Martin & Moyce (1952) for T <= 2.5 (an experiment whose front lags the "
                         "inviscid one: not an error that converges)")
        lines.append("")
        plots.append(plot_case(a, name, case, crow))
    return "\n".join(lines) + "\n", plots


def plot_case(a, name, case, crow):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print(f"{name}: no plot (this python has no matplotlib: try /usr/bin/python3)", file=sys.stderr)
        return None
    panels = {"taylorgreen": [("l1", "L1 in the box"), ("decay_error", "decay-rate error")],
              "poiseuille": [("l2", "L2 of u_x in the box")],
              "dambreak": [("front_error", "front 0.1-0.3 s vs finest uniform"),
                           ("impulse_error", "impulse 0.38-0.5 s vs finest uniform")],
              "cylinder": [("cd_error", "|Cd - 1.35| / 1.35"), ("st_error", "|St - 0.1645| / 0.1645")]}[name]
    fig, axes = plt.subplots(1, len(panels), figsize=(5.2 * len(panels), 4.2), squeeze=False)
    for ax, (key, title) in zip(axes[0], panels):
        for config, marker in zip(CONFIGS, "osd"):
            cr = sorted((r for r in crow if r["config"] == config and r.get("status") == "done"
                         and isinstance(r.get(key), (int, float)) and r[key] > 0), key=lambda r: r["res"])
            if not cr:
                continue
            ax.loglog([r["wall"] for r in cr], [r[key] for r in cr], marker=marker, label=config)
            for r in cr:
                ax.annotate(f"{finest_level(name, config, r['res']):g}", (r["wall"], r[key]), fontsize=7,
                            xytext=(3, 3), textcoords="offset points")
        ax.set_xlabel("solver wall time (s)")
        ax.set_ylabel(title)
        ax.set_title(f"{name}: {title} (labels: finest {case.unit})", fontsize=9)
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8)
    fig.tight_layout()
    path = os.path.join(a.out, f"{name}_error_vs_wall.png")
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--set", choices=sorted(SETS), default="small")
    ap.add_argument("--cases", default="", help="comma list (default: every case of the set)")
    ap.add_argument("--configs", default=",".join(CONFIGS))
    ap.add_argument("--vrsph", default=os.path.join(ROOT, "build", "vrsph"))
    ap.add_argument("--vrsph-post", default="", help="default: postprocessing/vrsph-post beside --vrsph")
    ap.add_argument("--gpu", action="store_true")
    ap.add_argument("--threads", type=int, default=0)
    ap.add_argument("--out", default="out/accuracy")
    ap.add_argument("--cyl-time", type=float, default=140.0, help="end time of the cylinder runs")
    ap.add_argument("--cyl-from", type=float, default=75.0, help="start of the cylinder's statistics window")
    ap.add_argument("--plot-only", action="store_true", help="tables and plots from the runs' accuracy.json")
    ap.add_argument("--reuse", action="store_true",
                    help="keep runs that finished before (their accuracy.json says done): errors again from their output")
    a = ap.parse_args()
    a.vrsph_post = a.vrsph_post or os.path.join(os.path.dirname(a.vrsph), "postprocessing", "vrsph-post")
    plan = SETS[a.set]
    names = a.cases.split(",") if a.cases else list(plan)
    unknown = [c for c in names if c not in plan]
    if unknown:
        sys.exit(f"--cases: {', '.join(unknown)} not in the {a.set} set (it has {', '.join(plan)})")
    cases = {"taylorgreen": TaylorGreen(), "poiseuille": Poiseuille(), "dambreak": DamBreak(),
             "cylinder": Cylinder(a.cyl_time, a.cyl_from)}
    configs = a.configs.split(",")
    if any(c not in CONFIGS for c in configs):
        sys.exit(f"--configs: each of {', '.join(configs)} must be one of {', '.join(CONFIGS)}")
    os.makedirs(a.out, exist_ok=True)
    if not a.plot_only and not os.path.exists(a.vrsph):
        sys.exit(f"{a.vrsph}: no vrsph program (build it, or give --vrsph)")
    rows = []
    for name in names:
        for config in configs:
            for res in plan[name]["uniform" if config == "uniform" else "vres"]:
                path = os.path.join(a.out, name, f"{config}_{res:g}", "accuracy.json")
                if a.plot_only:
                    if os.path.exists(path):
                        with open(path) as f:
                            rows.append(json.load(f))
                    continue
                r = run_one(a, name, cases[name], config, res, a.out)
                rows.append(r)
                err = r.get(cases[name].primary, float("nan"))
                print(f"{name} {config} {res:g}: {r.get('status')}, {r.get('wall', 0):.1f} s, "
                      f"{cases[name].primary} {err:.4g}", file=sys.stderr, flush=True)
    md, plots = report(a, cases, rows)
    with open(os.path.join(a.out, "accuracy.json"), "w") as f:
        json.dump(rows, f, indent=1)
    with open(os.path.join(a.out, "accuracy.md"), "w") as f:
        f.write(md)
    print(md)
    for p in plots:
        if p:
            print(f"plot: {p}", file=sys.stderr)
    failed = [r for r in rows if r.get("status") != "done"]
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
