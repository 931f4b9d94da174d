#!/usr/bin/env python3
"""Pressure and density against depth in the middle of the tank, fluid and wall particles, from the
last frame of one or more runs of the hydrostatic tank (needs VTK's Python module), against the
hydrostatic line. Shows where the fluid ends and the wall begins (the gap of DBC, none with mDBC).

    plot_wall_pressure.py OUT_DBC OUT_MDBC --labels DBC,mDBC --png wall_pressure.png
"""
import argparse
import glob
import os

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy

ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
ap.add_argument("runs", nargs="+", help="run output folders (with particles/*.vtp)")
ap.add_argument("--labels", help="comma-separated, one per run")
ap.add_argument("--png", default="wall_pressure.png")
ap.add_argument("--xmin", type=float, default=0.15)
ap.add_argument("--xmax", type=float, default=0.25)
a = ap.parse_args()
labels = a.labels.split(",") if a.labels else [os.path.basename(r.rstrip("/")) for r in a.runs]

fig, (axp, axr) = plt.subplots(1, 2, figsize=(9, 4.5), sharey=True)
H, rho0, g = None, 1000.0, 9.81
for run, label in zip(a.runs, labels):
    frame = sorted(glob.glob(os.path.join(run, "particles", "*.vtp")))[-1]
    r = vtk.vtkXMLPolyDataReader()
    r.SetFileName(frame)
    r.Update()
    o = r.GetOutput()
    x = vtk_to_numpy(o.GetPoints().GetData())
    pd = o.GetPointData()
    t, p, rho = (vtk_to_numpy(pd.GetArray(n)) for n in ("Type", "Press", "Rhop"))
    mid = (x[:, 0] > a.xmin) & (x[:, 0] < a.xmax) & (x[:, 2] < 0.06)
    fluid, wall = mid & (t == 1), mid & (t == 0)
    if H is None:
        H = x[t == 1, 2].max() + 0.005
    for m, marker, kind in ((fluid, "o", "fluid"), (wall, "s", "wall")):
        axp.plot(p[m], x[m, 2], marker, ms=3, label=f"{label} {kind}")
        axr.plot(rho[m], x[m, 2], marker, ms=3, label=f"{label} {kind}")
z = np.linspace(-0.035, 0.06, 50)
axp.plot(rho0 * g * (H - z), z, "k-", lw=1, label="rho0 g (H - z)")
axp.axhline(0.005, color="grey", lw=0.8, ls="--")
axr.axhline(0.005, color="grey", lw=0.8, ls="--")
axp.set_xlabel("pressure [Pa]")
axr.set_xlabel("density [kg/m^3]")
axp.set_ylabel("z [m] (wall surface dashed)")
axp.legend(fontsize=7)
axr.legend(fontsize=7)
fig.tight_layout()
fig.savefig(a.png, dpi=110)
print(a.png)
