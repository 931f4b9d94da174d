<?xml version="1.0" encoding="UTF-8" ?>
<!-- 2D hydrostatic tank with mDBC walls (Boundary=2): still water H = 0.3 m deep in a 0.4 m wide
     tank with four layers of boundary particles (mDBC needs walls at least as thick as the kernel
     support, 3.4 dp here). After the acoustic transient p = rho0 g (H - z) in the fluid, and the
     wall particles carry the same hydrostatic pressure, extrapolated from their ghost nodes. -->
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
        <pointmin x="-0.04" y="0" z="-0.04" />
        <pointmax x="0.44" y="0" z="0.42" />
      </definition>
      <commands>
        <mainlist>
          <setshapemode>actual | dp | bound</setshapemode>
          <setdrawmode mode="full" />
          <setmkfluid mk="0" />
          <drawbox>
            <boxfill>solid</boxfill>
            <point x="0" y="0" z="0" />
            <size x="0.4" y="0" z="0.3" />
          </drawbox>
          <setmkbound mk="0" />
          <drawbox>
            <boxfill>bottom | left | right</boxfill>
            <point x="0" y="0" z="0" />
            <size x="0.4" y="0" z="0.4" />
          </drawbox>
          <drawbox>
            <boxfill>bottom | left | right</boxfill>
            <point x="-0.01" y="0" z="-0.01" />
            <size x="0.42" y="0" z="0.41" />
          </drawbox>
          <drawbox>
            <boxfill>bottom | left | right</boxfill>
            <point x="-0.02" y="0" z="-0.02" />
            <size x="0.44" y="0" z="0.42" />
          </drawbox>
          <drawbox>
            <boxfill>bottom | left | right</boxfill>
            <point x="-0.03" y="0" z="-0.03" />
            <size x="0.46" y="0" z="0.43" />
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
      <parameter key="Visco" value="0.05" />
      <parameter key="ViscoBoundFactor" value="1" />
      <parameter key="DensityDT" value="2" comment="0:None, 1:Molteni, 2:Fourtakas, 3:Fourtakas(full)" />
      <parameter key="DensityDTvalue" value="0.1" />
      <parameter key="Shifting" value="0" />
      <parameter key="Boundary" value="2" comment="1:DBC, 2:mDBC" />
      <parameter key="SlipMode" value="1" comment="mDBC: 1 wall velocity, 2 no-slip, 3 free slip" />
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
