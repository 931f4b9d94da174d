<?xml version="1.0" encoding="UTF-8" ?>
<!-- Flow past a circular cylinder in 2D (x-z plane) at Re = U D / nu = 100: D/dx = 5, 20 D upstream, 40 D downstream, lateral period 60 D (periodic in z).
     Written by make_case.py from cylinder2d_ci.xml. D = 1, U = 1, rho0 = 1, nu = 0.01. -->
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
      <speedsound value="15" auto="false" comment="about 10 times the largest velocity" />
      <coefh value="1.2" />
      <cflnumber value="0.2" />
      <h value="0" auto="true" />
      <b value="0" auto="true" />
      <massbound value="0" auto="true" />
      <massfluid value="0" auto="true" />
    </constantsdef>
    <mkconfig boundcount="240" fluidcount="9" />
    <geometry>
      <definition dp="0.2">
        <pointmin x="-20.8" y="0" z="-30" />
        <pointmax x="40.8" y="0" z="30" comment="z: the period is pointmax - pointmin" />
      </definition>
      <commands>
        <mainlist>
          <setdrawmode mode="full" />
          <setmkfluid mk="0" />
          <drawbox>
            <boxfill>solid</boxfill>
            <point x="-20" y="0" z="-30" />
            <size x="59.9" y="0" z="59.9" />
          </drawbox>
          <setmkfluid mk="1" comment="inlet buffer: 4 layers left of x = -20" />
          <drawbox>
            <boxfill>solid</boxfill>
            <point x="-20.8" y="0" z="-30" />
            <size x="0.7" y="0" z="59.9" />
          </drawbox>
          <setmkfluid mk="2" comment="outlet buffer: 4 layers right of x = 40" />
          <drawbox>
            <boxfill>solid</boxfill>
            <point x="40" y="0" z="-30" />
            <size x="0.7" y="0" z="59.9" />
          </drawbox>
          <setmkbound mk="10" comment="the cylinder, D = 1, a little off the lattice's symmetry line" />
          <drawcylinder radius="0.5">
            <point x="0" y="-1" z="0.06" />
            <point x="0" y="1" z="0.06" />
          </drawcylinder>
        </mainlist>
      </commands>
    </geometry>
  <vres comment="4 levels, finest D/dx = 40">
      <bufferbox>
        <dpratio v="2" />
        <point x="-10" y="0" z="-12" />
        <endpoint x="30" y="0" z="12" />
        <bufferbox>
          <dpratio v="2" />
          <point x="-5" y="0" z="-5" />
          <endpoint x="15" y="0" z="5" />
          <bufferbox>
            <dpratio v="2" />
            <point x="-2" y="0" z="-2" />
            <endpoint x="5" y="0" z="2" />
          </bufferbox>
        </bufferbox>
      </bufferbox>
    </vres>
  </casedef>
  <execution>
    <special>
      <inout>
        <zone2d nonreflecting="true" comment="inlet: U imposed through the incoming characteristic">
          <particles mkfluid="1" direction="right" />
          <layers value="4" />
          <imposevelocity mode="1" comment="from rest: U ramps up linearly over 3 s (an impulsive start rings acoustically)">
            <velocitytimes>
              <timevalue time="0" v="0" />
              <timevalue time="3" v="1" />
            </velocitytimes>
          </imposevelocity>
          <imposerhop mode="0" pressure="0" />
        </zone2d>
        <zone2d comment="outlet: velocity extrapolated from the fluid, p = 0 imposed">
          <particles mkfluid="2" direction="left" />
          <layers value="4" />
          <imposevelocity mode="2" />
          <imposerhop mode="0" pressure="0" />
        </zone2d>
      </inout>
      <forces>
        <body mkbound="10" refvelocity="1" refarea="1" dragaxis="x" liftaxis="z">
          <center x="0" y="0" z="0.06" />
        </body>
      </forces>
      <probes interval="1">
        <line name="wake" x1="0.6" y1="0" z1="0.06" x2="39.5" y2="0" z2="0.06" points="390" />
        <line name="inflow" x1="-10" y1="0" z1="-29.8" x2="-10" y2="0" z2="29.8" points="300" />
        <line name="side" x1="0" y1="0" z1="0.75" x2="0" y2="0" z2="29.8" points="292" />
      </probes>
    </special>
    <parameters>
      <parameter key="StepAlgorithm" value="2" />
      <parameter key="Kernel" value="2" />
      <parameter key="ViscoTreatment" value="3" comment="laminar" />
      <parameter key="Visco" value="0.01" comment="nu = U D / Re" />
      <parameter key="ViscoBoundFactor" value="1" />
      <parameter key="DensityDT" value="1" />
      <parameter key="DensityDTvalue" value="0.1" />
      <parameter key="Shifting" value="3" />
      <parameter key="ShiftCoef" value="-2" />
      <parameter key="ShiftingModel" value="1" />
      <parameter key="Boundary" value="2" comment="mDBC" />
      <parameter key="SlipMode" value="2" comment="no-slip" />
      <parameter key="ZPeriodicIncX" value="0" />
      <parameter key="TimeMax" value="140" />
      <parameter key="TimeOut" value="1" />
      <parameter key="RhopOutMin" value="0.7" />
      <parameter key="RhopOutMax" value="1.3" />
    </parameters>
  </execution>
</case>
