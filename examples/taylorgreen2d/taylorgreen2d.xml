<?xml version="1.0" encoding="UTF-8" ?>
<!-- 2D Taylor-Green vortex, Re = 100, periodic unit square in the x-z plane (L = U = 1, nu = 0.01).
     The analytic field is set by the VRSPH extension <initials><taylorgreen>. The velocity amplitude
     decays as exp(-8 pi^2 t / Re) = exp(-0.7896 t). nx = 50 particles per side. -->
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
      <taylorgreen mkfluid="0" u0="1" length="1" />
    </initials>
  </casedef>
  <execution>
    <parameters>
      <parameter key="StepAlgorithm" value="2" />
      <parameter key="Kernel" value="2" />
      <parameter key="ViscoTreatment" value="3" comment="laminar" />
      <parameter key="Visco" value="0.01" comment="nu = U L / Re" />
      <parameter key="DensityDT" value="1" comment="Molteni-Colagrossi (no gravity)" />
      <parameter key="DensityDTvalue" value="0.1" />
      <parameter key="Shifting" value="1" comment="Fickian shifting" />
      <parameter key="ShiftCoef" value="-2" />
      <parameter key="ShiftingModel" value="1" comment="VRSPH: particle shifting technique of delta+-SPH (Sun et al. 2017), active at the stagnation points too" />
      <parameter key="XPeriodicIncZ" value="0" />
      <parameter key="ZPeriodicIncX" value="0" />
      <parameter key="TimeMax" value="1.0" />
      <parameter key="TimeOut" value="0.05" />
      <parameter key="RhopOutMin" value="0.7" />
      <parameter key="RhopOutMax" value="1.3" />
    </parameters>
  </execution>
</case>
