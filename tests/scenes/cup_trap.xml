<?xml version="1.0" encoding="UTF-8"?>
<!--
  A dead end for the local search (issue 21 item 1): a disk robot (radius 0.2 m, 1 m/s and
  1 m/s² per axis, as in scenes/teams) starts inside a cup open towards −x and must reach a
  goal behind the cup's back wall. The straight trajectory runs into the back wall; every move
  of its base points that lowers the collision rating pushes it into the back wall's middle or
  into a side wall, so moves, adds, deletes and the restart stall (no random moves here, as in
  the dissertation's Table 9.1). The way out is a detour in space: back out of the opening, round
  a side wall, then on to the goal. The global exploration (planner/explore.h) finds it.
-->
<scene>
  <units length="m" angle="deg"/>
  <parameters precision="0.01" step_size_prismatic="0.1" step_size_time="0.5" time_distance="0.25" max_random="0"/>
  <robot name="disk">
    <origin xyz="0 0 0.25"/>
    <link name="base"/>
    <link name="carriage"/>
    <link name="disk">
      <sphere radius="0.2"/>
      <inertial mass="10" inertia="0.16 0 0 0.16 0 0.16"/>
    </link>
    <joint name="x" type="prismatic" parent="base" child="carriage">
      <origin rpy="0 90 0"/>
      <limit lower="-2" upper="2" effort="100" velocity="1" acceleration="1"/>
    </joint>
    <joint name="y" type="prismatic" parent="carriage" child="disk">
      <origin rpy="-90 0 0"/>
      <limit lower="-2" upper="2" effort="100" velocity="1" acceleration="1"/>
    </joint>
  </robot>
  <obstacle name="back_wall">
    <box size="0.2 1.8 0.5"/>
    <pose x="0.6" y="0" z="0.25"/>
  </obstacle>
  <obstacle name="north_side">
    <box size="1.4 0.2 0.5"/>
    <pose x="0" y="0.8" z="0.25"/>
  </obstacle>
  <obstacle name="south_side">
    <box size="1.4 0.2 0.5"/>
    <pose x="0" y="-0.8" z="0.25"/>
  </obstacle>
  <task name="out_of_the_cup" robot="disk">
    <start t="0" q="0 0"/>
    <goal t="20" q="1.4 0"/>
  </task>
</scene>
