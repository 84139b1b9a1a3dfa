<?xml version="1.0"?>
<!-- tvplan test: a broken URDF (a package nobody names). -->
<robot name="unknown_package">
  <link name="base"/>
  <link name="arm">
    <collision><geometry><mesh filename="package://nowhere/arm.stl"/></geometry></collision>
  </link>
  <joint name="j1" type="revolute">
    <parent link="base"/>
    <child link="arm"/>
    <limit lower="0" upper="1" effort="1" velocity="1"/>
  </joint>
</robot>
