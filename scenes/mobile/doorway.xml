<?xml version="1.0" encoding="UTF-8"?>
<!--
  A differential-drive robot through a doorway that a sliding door closes, planned by the
  base-point planner (issue 16; doorway-holonomic.xml is the holonomic variant DKP plans).

  A wall along x = 0 (0.2 m thick) leaves a doorway of 1.2 m at |y| < 0.6 m. The door, a panel
  of 1.3 m x 0.2 m, rests beside the doorway at y = 1.25 m until t = 6 s and then slides shut at
  0.25 m/s, closing the doorway by t = 11 s. The robot: a cylinder of radius 0.3 m with a sensor
  box at its front, on two wheels 0.5 m apart (each at most 1 m/s and 1.5 m/s^2 over the ground),
  |v| <= 1 m/s, |a| <= 1 m/s^2, turning at most 120 deg/s. It starts at rest at (-2.5, -1.5)
  facing east and must rest at (2.5, 0.5), facing east, at t = 14 s. The straight drive
  between the two meets the wall's south part: it must aim for the doorway, turn there and be
  through before the door shuts. Its heading follows its motion (differential_drive.h): it
  turns on the spot at each base point and drives straight between them.
-->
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
    <planar_base x="x" y="y" heading="heading" max_speed="1" max_acceleration="1" max_turn_rate="120"
                 drive="differential">
      <wheels separation="0.5" max_speed="1" max_acceleration="1.5"/>
    </planar_base>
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
