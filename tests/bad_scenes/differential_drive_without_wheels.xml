<?xml version="1.0" encoding="UTF-8"?>
<!-- A differential drive without wheels. -->
<scene>
  <units length="m" angle="deg"/>

  <robot name="diffbot">
    <link name="world_base"/>
    <link name="carriage_x"/>
    <link name="carriage_y"/>
    <link name="body">
      <cylinder radius="0.3" length="0.4" xyz="0 0 0.2"/>
      <box size="0.1 0.2 0.1" xyz="0.18 0 0.45"/>
      <inertial mass="20" com="0 0 0.2" inertia="0.5 0 0 0.5 0 0.9"/>
    </link>
    <joint name="x" type="prismatic" parent="world_base" child="carriage_x">
      <origin rpy="0 90 0"/>
      <limit lower="-4" upper="4" effort="1000" velocity="1" acceleration="1"/>
    </joint>
    <joint name="y" type="prismatic" parent="carriage_x" child="carriage_y">
      <origin rpy="-90 0 0"/>
      <limit lower="-3" upper="3" effort="1000" velocity="1" acceleration="1"/>
    </joint>
    <!-- carriage_y's x axis is the world's down: turning by -90 deg about its y sets z up -->
    <joint name="heading" type="revolute" parent="carriage_y" child="body">
      <origin rpy="0 -90 0"/>
      <limit lower="-270" upper="270" effort="500" velocity="180" acceleration="360"/>
    </joint>
    <planar_base x="x" y="y" heading="heading" max_speed="1" max_acceleration="1" drive="differential"/>
  </robot>

  <obstacle name="wall_south">
    <box size="0.2 3 1"/>
    <pose x="0" y="-2.1" z="0.5"/>
  </obstacle>
  <obstacle name="wall_north">
    <box size="0.2 3 1"/>
    <pose x="0" y="2.1" z="0.5"/>
  </obstacle>
  <obstacle name="door">
    <box size="0.2 1.3 1"/>
    <formula x="0.25" y="1.25 - 0.25*clamp(t - 6, 0, 5)" z="0.5">
      <max_speed translational="0.25" rotational="0"/>
    </formula>
  </obstacle>

  <task name="through">
    <start t="0" q="-2.5 -1.5 0"/>
    <goal t="14" q="2.5 0.5 0"/>
  </task>
</scene>
