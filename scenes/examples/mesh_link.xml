<?xml version="1.0" encoding="UTF-8"?>
<!--
  Links and obstacles made of mesh files, with mass properties computed from a density.
  Written in millimetres and degrees; mesh paths are relative to this file.

  ../meshes/bar.stl is an ASCII STL box 300 × 40 × 40 mm reaching from x = 0 to x = 300 mm;
  ../meshes/wedge.obj a wedge 60 × 30 × 40 mm. The bar's file is in millimetres (scale 1);
  the wedge is drawn at twice its size as an obstacle (scale 2). Mirtich's algorithm gives
  the bar's mass properties from steel's density, 7850 kg/m³: 0.3 · 0.04 · 0.04 m³ · 7850
  = 3.768 kg with its centre of mass at x = 150 mm.
-->
<scene>
  <units length="mm" angle="deg"/>
  <gravity xyz="0 0 -9810"/>

  <robot name="pendulum">
    <origin xyz="0 0 500" rpy="90 0 0"/>
    <link name="mount">
      <box size="80 80 40" xyz="0 0 -40"/>
    </link>
    <link name="bar">
      <mesh file="../meshes/bar.stl" scale="1"/>
      <mesh file="../meshes/wedge.obj" xyz="300 0 -20"/>
      <inertial density="7850"/>
      <collision_centre xyz="150 0 0"/>
    </link>
    <joint name="swing" type="revolute" parent="mount" child="bar">
      <limit lower="-180" upper="180" effort="40" velocity="90" acceleration="180"/>
    </joint>
  </robot>

  <obstacle name="wedge">
    <mesh file="../meshes/wedge.obj" scale="2"/>
    <pose x="250" y="-30" z="100" yaw="0"/>
  </obstacle>

  <task name="swing_up" robot="pendulum">
    <start t="0" q="-90"/>
    <goal t="6" q="90"/>
  </task>
</scene>
