<?xml version="1.0" encoding="UTF-8" ?>
<!-- Uniform flow U = 1 through a periodic unit square (x-z plane, no gravity, c0 = 10,
     nu = 0.01) at dp 0.02, with one refinement box (dpratio 2) in the middle: the flow crosses both
     interfaces, so particles are created at the upstream buffers and removed downstream.
     Used by test_physics_vres. -->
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
      <speedsound value="10" auto="false" comment="Mach 0.1" />
      <coefh value="1.2" />
      <cflnumber value="0.2" />
      <h value="0" auto="true" />
      <b value="0" auto="true" />
      <massbound value="0" auto="true" />
      <massfluid value="0" auto="true" />
    </constantsdef>
    <mkconfig boundcount="240" fluidcount="9" />
    <geometry>
      <definition dp="0.02">
        <pointmin x="0" y="0" z="0" />
        <pointmax x="1" y="0" z="1" />
      </definition>
      <commands>
        <mainlist>
          <setmkfluid mk="0" />
          <drawbox>
            <boxfill>solid</boxfill>
            <point x="0" y="0" z="0" />
            <size x="0.98" y="0" z="0.98" comment="nodes 0 .. 1 - dp: the period is 1" />
          </drawbox>
        </mainlist>
      </commands>
    </geometry>
    <initials>
      <velocity mkfluid="0" x="1" y="0" z="0" />
    </initials>
    <vres>
      <bufferbox>
        <dpratio v="2" />
        <point x="0.3" y="0" z="0.3" />
        <size x="0.4" y="0" z="0.4" />
      </bufferbox>
    </vres>
  </casedef>
  <execution>
    <parameters>
      <parameter key="StepAlgorithm" value="2" />
      <parameter key="Kernel" value="2" />
      <parameter key="ViscoTreatment" value="3" comment="laminar" />
      <parameter key="Visco" value="0.01" comment="nu = U L / Re" />
      <parameter key="DensityDT" value="1" comment="Molteni-Colagrossi (no gravity)" />
      <parameter key="DensityDTvalue" value="0.1" />
      <parameter key="Shifting" value="0" />
      <parameter key="XPeriodicIncZ" value="0" />
      <parameter key="ZPeriodicIncX" value="0" />
      <parameter key="TimeMax" value="1.0" />
      <parameter key="TimeOut" value="0.05" />
      <parameter key="RhopOutMin" value="0.7" />
      <parameter key="RhopOutMax" value="1.3" />
    </parameters>
  </execution>
</case>
