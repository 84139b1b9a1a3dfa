<?xml version="1.0"?>
<!-- tvplan test: a broken URDF (limits in the wrong order). -->
<robot name="lower_above_upper">
  <link name="base"/>
  <link name="arm">
    <collision><geometry><box size="0.1 0.1 0.1"/></geometry></collision>
  </link>
  <joint name="j1" type="revolute">
    <parent link="base"/>
    <child link="arm"/>
    <limit lower="1" upper="-1" effort="1" velocity="1"/>
  </joint>
</robot>
