<?xml version="1.0" encoding="UTF-8" ?>
<!-- 2D Poiseuille start-up (Morris, Fox & Zhu 1997): fluid at rest between plates z = 0 and
     z = L = 1 mm, driven along x by a body force F = 1e-4 m/s^2 (given as gravity), nu = 1e-6 m^2/s,
     periodic in x. Walls are three layers of boundary particles centred half a spacing outside the
     plates, so the no-slip plane is at z = 0 and z = L. -->
<case>
  <casedef>
    <constantsdef>
      <lattice bound="1" fluid="1" />
      <gravity x="1e-4" y="0" z="0" units_comment="m/s^2: the driving body force" />
      <rhop0 value="1000" />
      <rhopgradient value="1" comment="no hydrostatic gradient across the channel" />
      <hswl value="0" auto="true" />
      <gamma value="7" />
      <speedsystem value="0" auto="true" />
      <coefsound value="20" />
      <speedsound value="0.00125" auto="false" comment="100 x the centreline velocity 1.25e-5 m/s" />
      <coefh value="1.2" />
      <cflnumber value="0.2" />
      <h value="0" auto="true" />
      <b value="0" auto="true" />
      <massbound value="0" auto="true" />
      <massfluid value="0" auto="true" />
    </constantsdef>
    <mkconfig boundcount="240" fluidcount="9" />
    <geometry>
      <definition dp="2.5e-5" units_comment="metres (m): L / 40">
        <pointmin x="0" y="0" z="-6.25e-5" />
        <pointmax x="4.9e-4" y="0" z="1.07e-3" />
      </definition>
      <commands>
        <mainlist>
          <setmkfluid mk="0" />
          <drawbox>
            <boxfill>solid</boxfill>
            <point x="0" y="0" z="0" />
            <size x="5e-4" y="0" z="1e-3" />
          </drawbox>
          <setmkbound mk="0" />
          <drawbox>
            <boxfill>solid</boxfill>
            <point x="0" y="0" z="-7.5e-5" />
            <size x="5e-4" y="0" z="7.5e-5" />
          </drawbox>
          <setmkbound mk="1" />
          <drawbox>
            <boxfill>solid</boxfill>
            <point x="0" y="0" z="1e-3" />
            <size x="5e-4" y="0" z="7.5e-5" />
          </drawbox>
        </mainlist>
      </commands>
    </geometry>
  </casedef>
  <execution>
    <parameters>
      <parameter key="StepAlgorithm" value="2" />
      <parameter key="Kernel" value="2" />
      <parameter key="ViscoTreatment" value="3" comment="laminar" />
      <parameter key="Visco" value="1e-6" comment="kinematic viscosity (m^2/s)" />
      <parameter key="ViscoBoundFactor" value="1" />
      <parameter key="WallNoSlip" value="1" comment="VRSPH: walls take 2 v_wall - v_fluid in the viscous terms (Adami et al. 2012)" />
      <parameter key="DensityDT" value="0" />
      <parameter key="XPeriodicIncZ" value="0" comment="periodic in x" />
      <parameter key="TimeMax" value="1.0" />
      <parameter key="TimeOut" value="0.05" />
      <parameter key="RhopOutMin" value="700" />
      <parameter key="RhopOutMax" value="1300" />
    </parameters>
  </execution>
</case>
