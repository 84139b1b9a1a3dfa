<?xml version="1.0" encoding="UTF-8"?>
<!-- issue 16: a start velocity above the joint's speed limit -->
<scene>
  <units length="m" angle="deg"/>
  <parameters planner="dkp" dkp_mode="optimal" precision="0.01"/>

  <robot name="disk">
    <origin xyz="0 0 0.2"/>
    <link name="base"/>
    <link name="carriage"/>
    <link name="body">
      <!-- the body's x axis is the world's vertical: rpy turns the cylinder's axis onto it -->
      <cylinder radius="0.3" length="0.4" rpy="0 90 0"/>
      <inertial mass="20" inertia="0.5 0 0 0.5 0 0.9"/>
    </link>
    <joint name="x" type="prismatic" parent="base" child="carriage">
      <origin rpy="0 90 0"/>
      <limit lower="-5" upper="5" effort="1000" velocity="1" acceleration="1"/>
    </joint>
    <joint name="y" type="prismatic" parent="carriage" child="body">
      <origin rpy="-90 0 0"/>
      <limit lower="-4" upper="4" effort="1000" velocity="1" acceleration="1"/>
    </joint>
  </robot>

  <task name="cross">
    <start t="0" q="-4 0" velocity="1.5 0"/>
    <goal t="30" q="4 0"/>
  </task>
</scene>
