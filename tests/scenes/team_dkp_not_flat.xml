<?xml version="1.0" encoding="UTF-8"?>
<!--
  Bad input for a team planned by DKP (issue 15; tests/teams_test.cpp): scenes/teams/crossing.xml
  with planner="dkp", and robot b's second joint revolute, so that b is no flat robot DKP can
  plan. `tvplan plan` must refuse it naming b's task line, exit 2, with no output.
-->
<scene>
  <units length="m" angle="deg"/>
  <parameters planner="dkp" step_size_prismatic="0.25" step_size_time="0.5"/>

  <robot name="a">
    <origin xyz="0 0 0.25"/>
    <link name="base"/>
    <link name="carriage"/>
    <link name="disk">
      <sphere radius="0.25"/>
      <inertial mass="10" inertia="0.25 0 0 0.25 0 0.25"/>
    </link>
    <joint name="x" type="prismatic" parent="base" child="carriage">
      <origin rpy="0 90 0"/>
      <limit lower="-3" upper="3" effort="100" velocity="1" acceleration="1"/>
    </joint>
    <joint name="y" type="prismatic" parent="carriage" child="disk">
      <origin rpy="-90 0 0"/>
      <limit lower="-3" upper="3" effort="100" velocity="1" acceleration="1"/>
    </joint>
  </robot>

  <robot name="b">
    <origin xyz="0 0 0.25"/>
    <link name="base"/>
    <link name="carriage"/>
    <link name="disk">
      <sphere radius="0.25"/>
      <inertial mass="10" inertia="0.25 0 0 0.25 0 0.25"/>
    </link>
    <joint name="x" type="prismatic" parent="base" child="carriage">
      <origin rpy="0 90 0"/>
      <limit lower="-3" upper="3" effort="100" velocity="1" acceleration="1"/>
    </joint>
    <joint name="y" type="revolute" parent="carriage" child="disk">
      <origin rpy="-90 0 0"/>
      <limit lower="-90" upper="90" effort="100" velocity="1" acceleration="1"/>
    </joint>
  </robot>

  <obstacle name="block_en">
    <box size="3.1 3.1 0.5"/>
    <pose x="1.95" y="1.95" z="0.25"/>
  </obstacle>
  <obstacle name="block_es">
    <box size="3.1 3.1 0.5"/>
    <pose x="1.95" y="-1.95" z="0.25"/>
  </obstacle>
  <obstacle name="block_wn">
    <box size="3.1 3.1 0.5"/>
    <pose x="-1.95" y="1.95" z="0.25"/>
  </obstacle>
  <obstacle name="block_ws">
    <box size="3.1 3.1 0.5"/>
    <pose x="-1.95" y="-1.95" z="0.25"/>
  </obstacle>

  <task name="west_east" robot="a">
    <start t="0" q="-2.5 0"/>
    <goal t="10" q="2.5 0"/>
  </task>
  <task name="south_north" robot="b">
    <start t="0" q="0 0"/>
    <goal t="10" q="0 45"/>
  </task>
</scene>
