<?xml version="1.0"?>
<!-- tvplan test: a broken URDF (a mimic of a joint that does not exist). -->
<robot name="mimic_unknown">
  <link name="base"/>
  <link name="arm">
    <collision><geometry><box size="0.1 0.1 0.1"/></geometry></collision>
  </link>
  <joint name="j1" type="revolute">
    <parent link="base"/>
    <child link="arm"/>
    <limit lower="0" upper="1" effort="1" velocity="1"/>
    <mimic joint="j0"/>
  </joint>
</robot>
