<?xml version="1.0" encoding="UTF-8"?>
<!--
  A disk robot through a doorway that a sliding door closes, planned by DKP (seed 002; issue 16).

  A wall along x = 0 (0.2 m thick) leaves a doorway of 1.2 m at |y| < 0.6 m. The door, a panel
  of 1.3 m x 0.2 m, rests beside the doorway at y = 1.25 m until t = 3 s and then slides shut at
  0.25 m/s, closing the doorway by t = 8 s. The robot (a vertical cylinder of radius 0.3 m,
  |v| <= 1 m/s, |a| <= 1 m/s^2 in norm) starts at (-2.5, -1.5) moving away from the wall at
  0.6 m/s and must come to rest at (2.5, 0.5) on the other side: it has to turn round and be
  through before the door shuts. The backtracking mode solves it (arrival 8.6 s); the optimal
  and greedy modes let their trees die out in front of the wall (one child per duration, seed 002
  section III-F) and report "not solved". The robot is holonomic (DKP refuses a differential
  drive); doorway.xml is the same doorway for a differential-drive robot and the base-point planner.
-->
<scene>
  <units length="m" angle="deg"/>
  <parameters planner="dkp" dkp_mode="backtracking"/>

  <robot name="disk">
    <origin xyz="0 0 0.2"/>
    <link name="base"/>
    <link name="carriage"/>
    <link name="body">
      <cylinder radius="0.3" length="0.4" rpy="0 90 0"/>
      <inertial mass="20" inertia="0.5 0 0 0.5 0 0.9"/>
    </link>
    <joint name="x" type="prismatic" parent="base" child="carriage">
      <origin rpy="0 90 0"/>
      <limit lower="-4" upper="4" effort="1000" velocity="1" acceleration="1"/>
    </joint>
    <joint name="y" type="prismatic" parent="carriage" child="body">
      <origin rpy="-90 0 0"/>
      <limit lower="-3" upper="3" effort="1000" velocity="1" acceleration="1"/>
    </joint>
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
    <formula x="0.25" y="1.25 - 0.25*clamp(t - 3, 0, 5)" z="0.5">
      <max_speed translational="0.25" rotational="0"/>
    </formula>
  </obstacle>

  <task name="through">
    <start t="0" q="-2.5 -1.5" velocity="-0.6 0"/>
    <goal t="30" q="2.5 0.5"/>
  </task>
</scene>
