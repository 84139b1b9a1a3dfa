<?xml version="1.0" encoding="UTF-8"?>
<!-- Bad scene: an OBJ file with vertices but no faces. -->
<scene>
  <robot name="arm">
    <link name="base"/>
    <link name="upper">
      <mesh file="meshes/points.obj"/>
      <inertial mass="1"/>
    </link>
    <joint name="shoulder" type="revolute" parent="base" child="upper">
      <limit lower="-3" upper="3" effort="50"/>
    </joint>
  </robot>
  <task name="move">
    <start t="0" q="0"/>
    <goal t="5" q="1"/>
  </task>
</scene>
