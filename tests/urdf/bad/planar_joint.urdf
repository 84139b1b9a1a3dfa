<?xml version="1.0"?>
<!-- tvplan test: a broken URDF (a planar joint). -->
<robot name="planar_joint">
  <link name="base"/>
  <link name="arm">
    <collision><geometry><box size="0.1 0.1 0.1"/></geometry></collision>
  </link>
  <joint name="j1" type="planar">
    <parent link="base"/>
    <child link="arm"/>
    <limit lower="0" upper="1" effort="1" velocity="1"/>
  </joint>
</robot>
