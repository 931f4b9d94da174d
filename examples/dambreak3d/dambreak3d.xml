<?xml version="1.0" encoding="UTF-8" ?>
<!-- 3D dam break, small: the 2D column (a = 0.2 m wide, 0.4 m high) across a 0.2 m wide tank
     (y), 1 m long, with two layers of wall particles on the bottom and the four sides. dp = 0.02 m:
     about 2.3k fluid and 8k boundary particles, a few minutes on 2 cores to 1 s. -->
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
      <coefh value="1.0" comment="h = coefh * sqrt(3 * dp^2) in 3D" />
      <cflnumber value="0.2" />
      <h value="0" auto="true" />
      <b value="0" auto="true" />
      <massbound value="0" auto="true" />
      <massfluid value="0" auto="true" />
    </constantsdef>
    <mkconfig boundcount="240" fluidcount="9" />
    <geometry>
      <definition dp="0.02" units_comment="metres (m)">
        <pointmin x="-0.04" y="-0.04" z="-0.04" />
        <pointmax x="1.04" y="0.24" z="0.64" />
      </definition>
      <commands>
        <mainlist>
          <setshapemode>actual | dp | bound</setshapemode>
          <setdrawmode mode="full" />
          <setmkfluid mk="0" />
          <drawbox>
            <boxfill>solid</boxfill>
            <point x="0" y="0" z="0" />
            <size x="0.2" y="0.2" z="0.4" />
          </drawbox>
          <setmkbound mk="0" />
          <drawbox>
            <boxfill>bottom | left | right | front | back</boxfill>
            <point x="0" y="0" z="0" />
            <size x="1.0" y="0.2" z="0.6" />
          </drawbox>
          <drawbox>
            <boxfill>bottom | left | right | front | back</boxfill>
            <point x="-0.02" y="-0.02" z="-0.02" />
            <size x="1.04" y="0.24" z="0.62" />
          </drawbox>
        </mainlist>
      </commands>
    </geometry>
  </casedef>
  <execution>
    <parameters>
      <parameter key="StepAlgorithm" value="2" comment="1:Verlet, 2:Symplectic" />
      <parameter key="Kernel" value="2" comment="1:Cubic spline, 2:Wendland" />
      <parameter key="ViscoTreatment" value="1" comment="1:Artificial, 2:Laminar+SPS, 3:Laminar" />
      <parameter key="Visco" value="0.1" comment="as the DualSPHysics dam-break example" />
      <parameter key="ViscoBoundFactor" value="1" />
      <parameter key="DensityDT" value="2" comment="0:None, 1:Molteni, 2:Fourtakas, 3:Fourtakas(full)" />
      <parameter key="DensityDTvalue" value="0.1" />
      <parameter key="Shifting" value="0" />
      <parameter key="CFLnumber" value="0.2" />
      <parameter key="TimeMax" value="1.0" units_comment="seconds" />
      <parameter key="TimeOut" value="0.02" units_comment="seconds" />
      <parameter key="RhopOutMin" value="700" />
      <parameter key="RhopOutMax" value="1300" />
      <simulationdomain>
        <posmin x="default" y="default" z="default" />
        <posmax x="default" y="default" z="default + 50%" />
      </simulationdomain>
    </parameters>
  </execution>
</case>
