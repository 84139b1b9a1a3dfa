<?xml version="1.0"?>
<!-- tvplan test: a broken URDF (a floating joint). -->
<robot name="floating_joint">
  <link name="base"/>
  <link name="arm">
    <collision><geometry><box size="0.1 0.1 0.1"/></geometry></collision>
  </link>
  <joint name="j1" type="floating">
    <parent link="base"/>
    <child link="arm"/>
  </joint>
</robot>
