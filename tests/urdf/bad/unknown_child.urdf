<?xml version="1.0"?>
<!-- tvplan test: a broken URDF (a joint to a link that does not exist). -->
<robot name="unknown_child">
  <link name="base"/>
  <joint name="j1" type="revolute">
    <parent link="base"/>
    <child link="nowhere"/>
    <limit lower="0" upper="1" effort="1" velocity="1"/>
  </joint>
</robot>
