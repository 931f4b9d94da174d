<?xml version="1.0" encoding="UTF-8" ?>
<!-- Test channel (tests/test_physics_open_boundary.cpp): 2D, periodic in z, inlet buffer on the
     left (4 layers), outlet buffer on the right, no walls. U = 1, rho0 = 1, nu = 0.01. -->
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
      <definition dp="0.05">
        <pointmin x="-1.2" y="0" z="0" />
        <pointmax x="3.2" y="0" z="1" comment="z: the period is pointmax - pointmin" />
      </definition>
      <commands>
        <mainlist>
          <setdrawmode mode="full" />
          <setmkfluid mk="0" />
          <drawbox>
            <boxfill>solid</boxfill>
            <point x="-1" y="0" z="0" />
            <size x="3.975" y="0" z="0.975" />
          </drawbox>
          <setmkfluid mk="1" comment="inlet buffer: 4 layers left of x = -1" />
          <drawbox>
            <boxfill>solid</boxfill>
            <point x="-1.2" y="0" z="0" />
            <size x="0.175" y="0" z="0.975" />
          </drawbox>
          <setmkfluid mk="2" comment="outlet buffer: 4 layers right of x = 3" />
          <drawbox>
            <boxfill>solid</boxfill>
            <point x="3" y="0" z="0" />
            <size x="0.175" y="0" z="0.975" />
          </drawbox>
                  </mainlist>
      </commands>
    </geometry>
  </casedef>
  <execution>
    <special>
      <inout>
        <zone2d comment="inlet: imposed U, extrapolated density">
          <particles mkfluid="1" direction="right" />
          <layers value="4" />
          <imposevelocity mode="1" comment="from rest: U ramps up linearly over 1 s (an impulsive start rings acoustically)">
            <velocitytimes>
              <timevalue time="0" v="0" />
              <timevalue time="1" v="1" />
            </velocitytimes>
          </imposevelocity>
          <imposerhop mode="2" />
        </zone2d>
        <zone2d comment="outlet: extrapolated velocity, imposed pressure p = 0">
          <particles mkfluid="2" direction="left" />
          <layers value="4" />
          <imposevelocity mode="2" />
          <imposerhop mode="0" pressure="0" />
        </zone2d>
      </inout>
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
                  <parameter key="ZPeriodicIncX" value="0" />
      <parameter key="TimeMax" value="4" />
      <parameter key="TimeOut" value="0.5" />
      <parameter key="RhopOutMin" value="0.7" />
      <parameter key="RhopOutMax" value="1.3" />
    </parameters>
  </execution>
</case>
