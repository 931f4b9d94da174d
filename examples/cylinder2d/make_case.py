#!/usr/bin/env python3
"""Writes a 2D cylinder case at Re = 100 from cylinder2d_ci.xml with another resolution and
domain: D/dx, upstream and downstream lengths and the lateral period, in diameters (D = 1).

    make_case.py --ddx 40 --upstream 16 --downstream 20 --lateral 20 --tmax 100 > cyl40.xml

    make_case.py --ddx 10 --vres=-3:10:3 --vres=-1.5:4:1.5 > cyl_vres.xml   (3 levels, finest D/dx 40)

The defaults (16 D upstream, 20 D downstream, a 20 D lateral period, the pressure outlet) are
those of cylinder2d_re100.xml. With 8 D upstream and the far-field outlet of the reduced case, St
was about 1.4% higher at D/dx = 20 and 30 (docs/results/cylinder-re100.md).
"""
import argparse
import math
import os
import re

ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
ap.add_argument("--ddx", type=int, required=True, help="particles per diameter D/dx")
ap.add_argument("--upstream", type=float, default=16.0)
ap.add_argument("--downstream", type=float, default=20.0)
ap.add_argument("--lateral", type=float, default=20.0, help="lateral period (blockage 1/lateral)")
ap.add_argument("--tmax", type=float, default=100.0)
ap.add_argument("--timeout", type=float, default=1.0)
ap.add_argument("--probe-interval", type=float, default=0.1,
                help="interval of the wake probe line (each sample copies every particle to the host on the GPU)")
ap.add_argument("--outlet", choices=["farfield", "pressure"], default="pressure",
                help="pressure: velocity extrapolated, p = 0 imposed (default); farfield: the reduced case's "
                     "non-reflecting u = U, p = 0")
ap.add_argument("--coefh", type=float, default=None, help="h = coefh sqrt(2) dp (default that of cylinder2d_ci.xml)")
ap.add_argument("--c0", type=float, default=None, help="speed of sound (default that of cylinder2d_ci.xml)")
ap.add_argument("--flow-probes", action="store_true",
                help="two more probe lines: across the inflow at x = -up/2, and beside the cylinder at x = 0")
ap.add_argument("--vres", action="append", default=[], metavar="X0:X1:ZH",
                help="a refinement box (dpratio 2) from x = X0 to X1 and z = -ZH to ZH, in D; repeat for nested "
                     "boxes, outermost first (--ddx is then the root's resolution)")
a = ap.parse_args()

dp = 1.0 / a.ddx
# Buffer layers: at least the kernel support 2 h = 2 coefh sqrt(2) dp (4 for the default 1.2).
layers = max(4, math.ceil(2 * (a.coefh or 1.2) * math.sqrt(2) - 1e-9))
up, down, half = a.upstream, a.downstream, a.lateral / 2
src = open(os.path.join(os.path.dirname(os.path.abspath(__file__)), "cylinder2d_ci.xml")).read()
head = (f"<!-- Flow past a circular cylinder in 2D (x-z plane) at Re = U D / nu = 100: D/dx = {a.ddx}, "
        f"{up:g} D upstream, {down:g} D downstream, lateral period {a.lateral:g} D (periodic in z).\n"
        f"     Written by make_case.py from cylinder2d_ci.xml. D = 1, U = 1, rho0 = 1, nu = 0.01. -->")
s = re.sub(r"<!--.*?-->", lambda m: head, src, count=1, flags=re.S)
f = lambda v: f"{v:.10g}"
s = s.replace('<definition dp="0.1">', f'<definition dp="{f(dp)}">')
s = s.replace('<pointmin x="-4.4" y="0" z="-4" />', f'<pointmin x="{f(-up - layers * dp)}" y="0" z="{f(-half)}" />')
s = s.replace('<pointmax x="10.4" y="0" z="4"', f'<pointmax x="{f(down + layers * dp)}" y="0" z="{f(half)}"')
zsize = f(2 * half - dp / 2)
s = s.replace('<point x="-4" y="0" z="-4" />\n            <size x="13.95" y="0" z="7.95" />',
              f'<point x="{f(-up)}" y="0" z="{f(-half)}" />\n            <size x="{f(up + down - dp / 2)}" y="0" z="{zsize}" />')
s = s.replace('<point x="-4.4" y="0" z="-4" />\n            <size x="0.35" y="0" z="7.95" />',
              f'<point x="{f(-up - layers * dp)}" y="0" z="{f(-half)}" />\n            <size x="{f((layers - 0.5) * dp)}" y="0" z="{zsize}" />')
s = s.replace('<point x="10" y="0" z="-4" />\n            <size x="0.35" y="0" z="7.95" />',
              f'<point x="{f(down)}" y="0" z="{f(-half)}" />\n            <size x="{f((layers - 0.5) * dp)}" y="0" z="{zsize}" />')
s = s.replace("4 layers left of x = -4", f"{layers} layers left of x = {f(-up)}").replace("4 layers right of x = 10", f"{layers} layers right of x = {f(down)}")
s = s.replace('<layers value="4" />', f'<layers value="{layers}" />')
off = 0.3 * dp
s = s.replace('z="0.03"', f'z="{f(off)}"').replace('z1="0.03"', f'z1="{f(off)}"').replace('z2="0.03"', f'z2="{f(off)}"')
s = s.replace('x2="9.6"', f'x2="{f(down - 0.5)}"').replace('points="91"', f'points="{int(round((down - 1.1) * 10)) + 1}"')
s = s.replace('<parameter key="TimeMax" value="60" />', f'<parameter key="TimeMax" value="{a.tmax:g}" />')
s = s.replace('<parameter key="TimeOut" value="1" />', f'<parameter key="TimeOut" value="{a.timeout:g}" />')
s = s.replace('<probes interval="0.1">', f'<probes interval="{a.probe_interval:g}">')
if a.outlet == "pressure":
    old = s[s.index('<zone2d nonreflecting="true" comment="outlet'):]
    old = old[:old.index("</zone2d>") + len("</zone2d>")]
    s = s.replace(old, f"""<zone2d comment="outlet: velocity extrapolated from the fluid, p = 0 imposed">
          <particles mkfluid="2" direction="left" />
          <layers value="{layers}" />
          <imposevelocity mode="2" />
          <imposerhop mode="0" pressure="0" />
        </zone2d>""")
if a.coefh is not None:
    s = s.replace('<coefh value="1.2" />', f'<coefh value="{a.coefh:g}" />')
if a.c0 is not None:
    s = s.replace('<speedsound value="15" auto="false"', f'<speedsound value="{a.c0:g}" auto="false"')
if a.flow_probes:
    wake = s[s.index('<line name="wake"'):]
    wake = wake[:wake.index("/>") + 2]
    xi = -up / 2
    s = s.replace(wake, wake + f"""
        <line name="inflow" x1="{f(xi)}" y1="0" z1="{f(-half + dp)}" x2="{f(xi)}" y2="0" z2="{f(half - dp)}" points="{int(round(a.lateral * 5))}" />
        <line name="side" x1="0" y1="0" z1="{f(0.75)}" x2="0" y2="0" z2="{f(half - dp)}" points="{int(round((half - 0.75) * 10))}" />""")
if a.vres:
    boxes = [tuple(float(v) for v in spec.split(":")) for spec in a.vres]
    xml, indent = "", "      "
    for x0, x1, zh in boxes:
        xml += (f'{indent}<bufferbox>\n{indent}  <dpratio v="2" />\n'
                f'{indent}  <point x="{f(x0)}" y="0" z="{f(-zh)}" />\n'
                f'{indent}  <endpoint x="{f(x1)}" y="0" z="{f(zh)}" />\n')
        indent += "  "
    for _ in boxes:
        indent = indent[:-2]
        xml += f"{indent}</bufferbox>\n"
    finest = a.ddx * 2 ** len(boxes)
    s = s.replace("</casedef>", f"<vres comment=\"{len(boxes) + 1} levels, finest D/dx = {finest}\">\n{xml}    </vres>\n  </casedef>", 1)
assert s.count(f'dp="{f(dp)}"') == 1
print(s, end="")
