#!/usr/bin/env python3
"""Writes the seed's sphere at Re = U D / nu = 300 in 3D (D = 1, U = 1, rho0 = 1, nu = 1/300):
10 D upstream, 20 D downstream, a 15 D x 15 D cross-section, the sphere's centre at the origin
(a little off the lattice's symmetry, so that the wake chooses its plane by itself).

    make_case.py --ddx 6.25 --levels 4 > sphere.xml      (the seed: finest D/dx 100, ~1e7 particles)
    make_case.py --ddx 3 --levels 2 --tmax 5 > ci.xml    (a pipeline check on a CPU)

- Inlet: U imposed through the incoming characteristic, ramped from rest over --ramp; outlet:
  the far field u = U, p = 0 (the reduced cylinder's non-reflecting zones, docs/design.md).
- Lateral boundaries: periodic in y and z. The seed uses free-slip walls; a 15 D period leaves a
  blockage of pi / 4 / 225 = 0.35% and no wall boundary layer, and a periodic side costs nothing
  per particle, where a free-slip mDBC wall would need its own layers at every level it crosses.
- No-slip mDBC on the sphere (`drawsphere`), forces on it (refarea pi D^2 / 4), and a wake
  centreline probe from x = 0.6 D to 10 D.
- Refinement: --levels nested boxes at dpratio 2 (finest D/dx = ddx 2^levels). The finest holds
  the sphere and its near wake, x in [-0.75, 1.75] D, |y|, |z| <= 0.75 D (--inner X0:X1:HALF;
  widened where its parent's buffer and margin, 9 of the parent's dp from each face, need more);
  each box around it lies the depth of its parent's parent's buffer and margin (9 dp of that
  level in 3D at coefh 1.2) plus one dp of slack beyond the box it holds, the least the nesting
  rule allows (docs/design.md, "Nested boxes"), and --wake adds length downstream to every box
  but the finest. A set that does not fit the cross-section is refused here with the reason.
- The cost before running it: bench/estimate-cost.py CASE.xml --tmax T --nu 0.00333 (particles per
  level from `vrsph gencase`, buffers included, and the steps of each level; examples/sphere3d/README.md).
"""
import argparse
import math
import sys

ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
ap.add_argument("--ddx", type=float, required=True, help="root particles per diameter D/dx")
ap.add_argument("--levels", type=int, default=4, choices=range(0, 5))
ap.add_argument("--inner", default="-0.75:1.75:0.75", metavar="X0:X1:HALF",
                help="the finest box: x from X0 to X1, |y|, |z| <= HALF (D)")
ap.add_argument("--wake", type=float, default=0.0, help="length added downstream to every box but the finest (D)")
ap.add_argument("--upstream", type=float, default=10.0)
ap.add_argument("--downstream", type=float, default=20.0)
ap.add_argument("--lateral", type=float, default=15.0, help="the cross-section's side (the lateral period)")
ap.add_argument("--tmax", type=float, default=200.0)
ap.add_argument("--timeout", type=float, default=5.0)
ap.add_argument("--ramp", type=float, default=3.0, help="inlet ramp from rest (s)")
ap.add_argument("--c0", type=float, default=15.0, help="speed of sound (about 10x the largest velocity)")
ap.add_argument("--lts", choices=["on", "off"], default="on")
a = ap.parse_args()

dp = 1.0 / a.ddx
coefh = 1.2
layers = max(4, math.ceil(2 * coefh * math.sqrt(3) - 1e-9))  # the 3D kernel support 2 h, h = coefh sqrt(3) dp
up, down, half = a.upstream, a.downstream, a.lateral / 2


def nested_boxes():
    """The refinement boxes, outermost first, as (x0, x1, half width in y and z): each the one it
    holds grown by its own parent's buffer rows (buffsizeh 2, to the nearest dp), margin rows (2 h,
    up) and one dp for snapping, all in that parent's dp."""
    support = 2 * coefh * math.sqrt(3)  # 2 h in dp
    rows = max(1, math.floor(support + 0.5)) + math.ceil(support - 1e-9) + 1
    x0, x1, hw = (float(v) for v in a.inner.split(":"))
    # The finest box's hole holds its parent's buffer and margin from both sides: widened to fit.
    least = (rows - 0.5) * dp / 2 ** (a.levels - 1)
    hw = max(hw, least)
    x1 = max(x1, x0 + 2 * least)
    boxes = [(x0, x1, hw)]
    for k in range(a.levels - 1, 0, -1):  # box k holds box k + 1; its parent has dp / 2^(k - 1)
        g = rows * dp / 2 ** (k - 1)
        x0, x1, hw = x0 - g, x1 + g + a.wake, hw + g
        boxes.insert(0, (x0, x1, hw))
    if boxes:
        # The outermost grown by its own buffer and margin must stay inside the case domain.
        grow = (rows - 1) * dp / 2
        bx0, bx1, bh = boxes[0]
        if bx0 - grow < -up or bx1 + grow > down or bh + grow > half:
            sys.exit(f"make_case.py: {a.levels} boxes from --inner {a.inner} at root D/dx {a.ddx:g} need the outermost "
                     f"[{bx0:g}, {bx1:g}] x +-{bh:g} D, grown by {grow:g}, inside the domain [{-up:g}, {down:g}] x "
                     f"+-{half:g}: fewer levels, a finer root, or a smaller --inner")
    return boxes


BOXES = nested_boxes() if a.levels else []
f = lambda v: f"{v:.10g}"


x0, x1 = -up - layers * dp, down + layers * dp
size = lambda v: f(v - dp / 2)


def fluid_box(mk, comment, x, length):
    """A fluid block over the whole cross-section from x, length long (lattice nodes inside)."""
    note = f' comment="{comment}"' if comment else ""
    return f"""          <setmkfluid mk="{mk}"{note} />
          <drawbox>
            <boxfill>solid</boxfill>
            <point x="{f(x)}" y="{f(-half)}" z="{f(-half)}" />
            <size x="{length}" y="{size(2 * half)}" z="{size(2 * half)}" />
          </drawbox>"""


def zone(mk, direction, sign, comment):
    """A non-reflecting open-boundary zone of the buffer mkfluid: velocity ramped to sign U."""
    return f"""        <zone3d nonreflecting="true" comment="{comment}">
          <particles mkfluid="{mk}" direction="{direction}" />
          <layers value="{layers}" />
          <imposevelocity mode="1">
            <velocitytimes>
              <timevalue time="0" v="0" />
              <timevalue time="{f(a.ramp)}" v="{sign}1" />
            </velocitytimes>
          </imposevelocity>
          <imposerhop mode="0" pressure="0" />
        </zone3d>"""


vres = ""
if a.levels:
    vres = "    <vres>\n"
    indent = "      "
    for k, (bx0, bx1, bh) in enumerate(BOXES):
        vres += f"""{indent}<bufferbox>
{indent}  <dpratio v="2" />
{indent}  <point x="{f(bx0)}" y="{f(-bh)}" z="{f(-bh)}" />
{indent}  <endpoint x="{f(bx1)}" y="{f(bh)}" z="{f(bh)}" />
"""
        indent += "  "
    for k in reversed(range(a.levels)):
        indent = indent[:-2]
        vres += f"{indent}</bufferbox>\n"
    vres += "    </vres>\n"

print(f"""<?xml version="1.0" encoding="UTF-8" ?>
<!-- Flow past a sphere in 3D at Re = U D / nu = 300: root D/dx = {a.ddx:g}, {a.levels} nested boxes at dpratio 2
     (finest D/dx {a.ddx * 2 ** a.levels:g}), {up:g} D upstream, {down:g} D downstream, a {a.lateral:g} D x {a.lateral:g} D
     cross-section periodic in y and z. Written by examples/sphere3d/make_case.py. D = 1, U = 1, rho0 = 1. -->
<case>
  <casedef>
    <constantsdef>
      <lattice bound="1" fluid="1" />
      <gravity x="0" y="0" z="0" />
      <rhop0 value="1" />
      <rhopgradient value="1" />
      <hswl value="0" auto="true" />
      <gamma value="7" />
      <speedsystem value="0" auto="true" />
      <coefsound value="20" />
      <speedsound value="{f(a.c0)}" auto="false" />
      <coefh value="{coefh}" />
      <cflnumber value="0.2" />
      <h value="0" auto="true" />
      <b value="0" auto="true" />
      <massbound value="0" auto="true" />
      <massfluid value="0" auto="true" />
    </constantsdef>
    <mkconfig boundcount="240" fluidcount="9" />
    <geometry>
      <definition dp="{f(dp)}">
        <pointmin x="{f(x0)}" y="{f(-half)}" z="{f(-half)}" />
        <pointmax x="{f(x1)}" y="{f(half)}" z="{f(half)}" comment="y, z: the period is pointmax - pointmin" />
      </definition>
      <commands>
        <mainlist>
          <setdrawmode mode="full" />
{fluid_box(0, "", -up, size(up + down))}
{fluid_box(1, f"inlet buffer: {layers} layers before x = {f(-up)}", x0, f((layers - 0.5) * dp))}
{fluid_box(2, f"outlet buffer: {layers} layers after x = {f(down)}", down, f((layers - 0.5) * dp))}
          <setmkbound mk="10" comment="the sphere, D = 1, a little off the lattice's symmetry" />
          <drawsphere radius="0.5">
            <point x="0" y="0.011" z="0.023" />
          </drawsphere>
        </mainlist>
      </commands>
    </geometry>
{vres}  </casedef>
  <execution>
    <special>
      <inout>
{zone(1, "right", "", "inlet: U imposed through the incoming characteristic")}
{zone(2, "left", "-", "outlet: far field u = U, p = 0 through the incoming characteristic")}
      </inout>
      <forces>
        <body mkbound="10" refvelocity="1" refarea="{f(math.pi / 4)}" dragaxis="x" liftaxis="z">
          <center x="0" y="0.011" z="0.023" />
        </body>
      </forces>
      <probes interval="0.5">
        <line name="wake" x1="0.6" y1="0.011" z1="0.023" x2="10" y2="0.011" z2="0.023" points="95" />
      </probes>
    </special>
    <lts active="{'true' if a.lts == 'on' else 'false'}" />
    <parameters>
      <parameter key="StepAlgorithm" value="2" />
      <parameter key="Kernel" value="2" />
      <parameter key="ViscoTreatment" value="3" comment="laminar" />
      <parameter key="Visco" value="{f(1 / 300)}" comment="nu = U D / Re" />
      <parameter key="ViscoBoundFactor" value="1" />
      <parameter key="DensityDT" value="1" />
      <parameter key="DensityDTvalue" value="0.1" />
      <parameter key="Shifting" value="3" />
      <parameter key="ShiftCoef" value="-2" />
      <parameter key="ShiftingModel" value="1" />
      <parameter key="Boundary" value="2" comment="mDBC" />
      <parameter key="SlipMode" value="2" comment="no-slip" />
      <parameter key="YPeriodicIncZ" value="0" />
      <parameter key="ZPeriodicIncY" value="0" />
      <parameter key="TimeMax" value="{f(a.tmax)}" />
      <parameter key="TimeOut" value="{f(a.timeout)}" />
      <parameter key="RhopOutMin" value="0.7" />
      <parameter key="RhopOutMax" value="1.3" />
    </parameters>
  </execution>
</case>""")
