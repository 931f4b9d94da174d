#!/usr/bin/env python3
"""CTest post_plot_scripts: runs postprocessing/plot_forces.py and plot_probes.py (the copies next
to vrsph-post) on synthetic CSVs, through vrsph-post, and checks that each PNG exists and is a
non-empty PNG. Exits 77 (skipped) when matplotlib is missing."""
import argparse
import math
import os
import subprocess
import sys

SKIP = 77
PNG_MAGIC = b"\x89PNG\r\n\x1a\n"


def write_forces(path, f, amp, cd_mean):
    with open(path, "w") as out:
        out.write("time,body,fx,fy,fz,cd,cl\n")
        for i in range(8001):
            t = 0.05 * i
            cd = cd_mean + 0.01 * math.sin(4 * math.pi * f * t)
            cl = amp * math.sin(2 * math.pi * f * t)
            out.write(f"{t:.6f},1,0,0,0,{cd:.9f},{cl:.9f}\n{t:.6f},2,0,0,0,0.5,0\n")


def write_probes(path, scale):
    with open(path, "w") as out:
        out.write("time,probe,index,x,y,z,vx,vy,vz,p,rho,shepard\n")
        for k in range(200):
            t = 0.01 * k
            for i in range(21):
                x = 0.1 * i
                if i == 10:  # inside the body: never sampled
                    out.write(f"{t},centre,{i},{x},0.5,0,nan,nan,nan,nan,nan,0\n")
                    continue
                vx = scale * (1 - math.exp(-abs(x - 1))) + 0.1 * math.sin(2 * math.pi * t)
                out.write(f"{t},centre,{i},{x},0.5,0,{vx},0,0,{100 * x},1000,1\n")


def run(cmd):
    print("+", " ".join(cmd), flush=True)
    result = subprocess.run(cmd, capture_output=True, text=True)
    sys.stdout.write(result.stdout)
    if result.returncode != 0:
        sys.exit(f"failed ({result.returncode}):\n{result.stderr}")


def check_png(path):
    if not os.path.isfile(path):
        sys.exit(f"missing {path}")
    with open(path, "rb") as f:
        head = f.read(8)
    if os.path.getsize(path) < 1000 or head != PNG_MAGIC:
        sys.exit(f"{path}: empty or not a PNG ({os.path.getsize(path)} bytes)")
    print(f"ok {path} ({os.path.getsize(path)} bytes)")


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--vrsph-post", required=True, dest="vrsph_post")
    ap.add_argument("--work", required=True, help="scratch folder")
    args = ap.parse_args()
    try:
        import matplotlib  # noqa: F401
    except ImportError:
        print(f"SKIPPED: matplotlib is not installed for {sys.executable}")
        return SKIP

    scripts = os.path.dirname(os.path.abspath(args.vrsph_post))
    py = sys.executable
    w = args.work
    os.makedirs(w, exist_ok=True)
    for name in os.listdir(w):
        if name.endswith(".png"):
            os.remove(os.path.join(w, name))

    a, b = os.path.join(w, "forces_a.csv"), os.path.join(w, "forces_b.csv")
    write_forces(a, 0.165, 0.33, 1.35)
    write_forces(b, 0.17, 0.30, 1.40)
    # PSDs written by vrsph-post, then given to the script...
    psd = []
    for name, src in (("a", a), ("b", b)):
        psd.append(os.path.join(w, f"psd_{name}.csv"))
        run([args.vrsph_post, "forces", src, "--from", "20", "--body", "1", "--psd", psd[-1]])
    run([py, os.path.join(scripts, "plot_forces.py"), a, b, "--labels", "uniform,lts", "--body", "1",
         "--from", "20", "--psd", *psd, "--length", "1", "--velocity", "1", "--out", w, "--prefix", "given"])
    check_png(os.path.join(w, "given_coefficients.png"))
    check_png(os.path.join(w, "given_cl_psd.png"))
    # ... and computed by the script through the vrsph-post next to it.
    run([py, os.path.join(scripts, "plot_forces.py"), a, "--body", "1", "--from", "20", "--out", w,
         "--prefix", "auto"])
    check_png(os.path.join(w, "auto_coefficients.png"))
    check_png(os.path.join(w, "auto_cl_psd.png"))

    stats = []
    for name, scale in (("uniform", 1.0), ("lts", 1.05)):
        probes = os.path.join(w, f"probes_{name}.csv")
        write_probes(probes, scale)
        stats.append(os.path.join(w, f"probe_stats_{name}.csv"))
        run([args.vrsph_post, "probes", probes, "--from", "0.5", "--csv", stats[-1]])
    out = os.path.join(w, "profile_centre.png")
    run([py, os.path.join(scripts, "plot_probes.py"), *stats, "--labels", "uniform,lts", "--probe", "centre",
         "--field", "vx", "p", "--axis", "s", "--out", out])
    check_png(out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
