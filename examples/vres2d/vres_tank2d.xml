<?xml version="1.0" encoding="UTF-8" ?>
<!-- A 2D tank of still water, 1.0 m x 0.8 m at dp 0.02, with one refinement box
     (dpratio 2) in the interior, in DualSPHysics's <vres> syntax. Used by test_vres_generation and test_physics_vres. -->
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
      <definition dp="0.02" units_comment="metres (m)">
        <pointmin x="-0.06" y="0" z="-0.2" />
        <pointmax x="1.06" y="0" z="1.0" />
      </definition>
      <commands>
        <mainlist>
          <setshapemode>actual | dp | bound</setshapemode>
          <setdrawmode mode="full" />
          <setmkfluid mk="0" />
          <drawbox>
            <boxfill>solid</boxfill>
            <point x="0" y="0" z="0" />
            <size x="1.0" y="0" z="0.8" />
          </drawbox>
          <setmkbound mk="0" />
          <drawbox comment="walls 0.04 thick (3 layers at dp 0.02, 5 at 0.01): at least a kernel support at both">
            <boxfill>solid</boxfill>
            <point x="-0.04" y="0" z="-0.04" />
            <size x="0.04" y="0" z="0.94" />
          </drawbox>
          <drawbox>
            <boxfill>solid</boxfill>
            <point x="1.0" y="0" z="-0.04" />
            <size x="0.04" y="0" z="0.94" />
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
      <buffsizeh v="2.0" />
      <bufferbox>
        <dpratio v="2" />
        <point x="0.3" y="0" z="0.2" />
        <size x="0.4" y="0" z="0.4" />
        <buffsizeh v="2.0" />
        <overlappingh v="0" />
      </bufferbox>
    </vres>
  </casedef>
  <execution>
    <parameters>
      <parameter key="StepAlgorithm" value="2" comment="1:Verlet, 2:Symplectic" />
      <parameter key="Kernel" value="2" comment="1:Cubic spline, 2:Wendland" />
      <parameter key="ViscoTreatment" value="1" comment="1:Artificial, 2:Laminar+SPS, 3:Laminar" />
      <parameter key="Visco" value="0.05" />
      <parameter key="ViscoBoundFactor" value="1" />
      <parameter key="DensityDT" value="2" comment="0:None, 1:Molteni, 2:Fourtakas, 3:Fourtakas(full)" />
      <parameter key="DensityDTvalue" value="0.1" />
      <parameter key="Shifting" value="0" />
      <parameter key="CFLnumber" value="0.2" />
      <parameter key="TimeMax" value="1.0" units_comment="seconds" />
      <parameter key="TimeOut" value="0.05" units_comment="seconds" />
      <parameter key="RhopOutMin" value="700" />
      <parameter key="RhopOutMax" value="1300" />
      <simulationdomain>
        <posmin x="default" y="default" z="default" />
        <posmax x="default" y="default" z="default" />
      </simulationdomain>
    </parameters>
  </execution>
</case>
