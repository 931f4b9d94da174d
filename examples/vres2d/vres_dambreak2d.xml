<?xml version="1.0" encoding="UTF-8" ?>
<!-- The 2D dam break of examples/dambreak2d (a 0.2 m x 0.4 m water column in a 1.0 m x 0.6 m tank)
     at dp 0.01 m, with the surge's path and the impact corner refined (dpratio 2, dp 0.005 m): the
     box holds the right wall, the bottom from x = 0.4 m (where the surge front is at t = 0.2 s) and
     the run-up, so the walls cross its interfaces and are mDBC at both resolutions (DBC walls in a
     buffer are refused). A box that starts at the wall's side only (x = 0.7) gets the surge with the
     coarse run's lag, and the impact 10 ms late and a third weaker (docs/results/vres.md). The domain reaches past the walls by the
     box's buffer and margin. Used by test_physics_vres_dambreak. -->
<case>
  <casedef>
    <constantsdef>
      <lattice bound="1" fluid="1" />
      <gravity x="0" y="0" z="-9.81" units_comment="m/s^2" />
      <rhop0 value="1000" units_comment="kg/m^3" />
      <rhopgradient value="2" comment="1:rhop0, 2:water column, 3:max water height" />
      <hswl value="0" auto="true" units_comment="metres (m)" />
      <gamma value="7" />
      <speedsystem value="0" auto="true" />
      <coefsound value="20" />
      <speedsound value="0" auto="true" />
      <coefh value="1.2" comment="h = coefh * sqrt(2 * dp^2) in 2D" />
      <cflnumber value="0.2" />
      <h value="0" auto="true" />
      <b value="0" auto="true" />
      <massbound value="0" auto="true" />
      <massfluid value="0" auto="true" />
    </constantsdef>
    <mkconfig boundcount="240" fluidcount="9" />
    <geometry>
      <definition dp="0.01" units_comment="metres (m)">
        <pointmin x="-0.1" y="0" z="-0.2" />
        <pointmax x="1.2" y="0" z="0.7" />
      </definition>
      <commands>
        <mainlist>
          <setshapemode>actual | dp | bound</setshapemode>
          <setdrawmode mode="full" />
          <setmkfluid mk="0" />
          <drawbox>
            <boxfill>solid</boxfill>
            <point x="0" y="0" z="0" />
            <size x="0.2" y="0" z="0.4" />
          </drawbox>
          <setmkbound mk="0" />
          <drawbox comment="walls 0.04 thick: at least a kernel support (0.034 at dp 0.01) at both dp">
            <boxfill>solid</boxfill>
            <point x="-0.04" y="0" z="-0.04" />
            <size x="0.04" y="0" z="0.64" />
          </drawbox>
          <drawbox>
            <boxfill>solid</boxfill>
            <point x="1.0" y="0" z="-0.04" />
            <size x="0.04" y="0" z="0.64" />
          </drawbox>
          <drawbox>
            <boxfill>solid</boxfill>
            <point x="-0.04" y="0" z="-0.04" />
            <size x="1.08" y="0" z="0.04" />
          </drawbox>
        </mainlist>
      </commands>
    </geometry>
    <vres>
      <bufferbox>
        <dpratio v="2" />
        <point x="0.4" y="0" z="-0.1" />
        <endpoint x="1.1" y="0" z="0.5" />
      </bufferbox>
    </vres>
  </casedef>
  <execution>
    <parameters>
      <parameter key="StepAlgorithm" value="2" comment="1:Verlet, 2:Symplectic" />
      <parameter key="Kernel" value="2" comment="1:Cubic spline, 2:Wendland" />
      <parameter key="ViscoTreatment" value="1" comment="1:Artificial, 2:Laminar+SPS, 3:Laminar" />
      <parameter key="Visco" value="0.1" comment="as the DualSPHysics dam-break example" />
      <parameter key="ViscoBoundFactor" value="1" />
      <parameter key="Boundary" value="2" comment="1:DBC, 2:mDBC" />
      <parameter key="SlipMode" value="1" comment="mDBC: 1 the wall's velocity (as DBC)" />
      <parameter key="DensityDT" value="2" comment="0:None, 1:Molteni, 2:Fourtakas, 3:Fourtakas(full)" />
      <parameter key="DensityDTvalue" value="0.1" />
      <parameter key="Shifting" value="0" />
      <parameter key="CFLnumber" value="0.2" />
      <parameter key="TimeMax" value="1.0" units_comment="seconds" />
      <parameter key="TimeOut" value="0.01" units_comment="seconds" />
      <parameter key="RhopOutMin" value="700" />
      <parameter key="RhopOutMax" value="1300" />
      <simulationdomain>
        <posmin x="default" y="default" z="default" />
        <posmax x="default" y="default" z="default + 50%" />
      </simulationdomain>
    </parameters>
  </execution>
</case>
