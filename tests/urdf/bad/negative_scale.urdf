<?xml version="1.0"?>
<!-- tvplan test: a broken URDF (a mirrored mesh). -->
<robot name="negative_scale">
  <link name="base"/>
  <link name="arm">
    <collision><geometry><mesh filename="../testpkg/meshes/tetra_mm.stl" scale="-0.001 0.001 0.001"/></geometry></collision>
  </link>
  <joint name="j1" type="revolute">
    <parent link="base"/>
    <child link="arm"/>
    <limit lower="0" upper="1" effort="1" velocity="1"/>
  </joint>
</robot>
