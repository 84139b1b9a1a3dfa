<?xml version="1.0" encoding="UTF-8"?>
<!--
  A disk robot among moving disks, planned by DKP (seed 002; issue 16).

  The robot is a vertical cylinder of radius 0.3 m (height 0.4 m) on two prismatic joints x and
  y [m] in a 10 m x 8 m hall (the joint limits), at most 1 m/s and 1 m/s^2 in norm (the
  per-axis limits of 1 give S+ = A+ = 1). It starts at (-4, 0) already moving at 0.5 m/s east
  and must come to rest at (4, 0). Three disks of radius 0.4 m cross its way: two go north and
  south across the middle at 0.6 m/s, one goes west along y = 1.2 at 0.5 m/s; two static posts
  stand near the line. `tvplan plan scenes/mobile/disk-among-moving-disks.xml` (the scene asks for
  planner="dkp") writes the trajectory, its verification and a top view of the path.
-->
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

  <obstacle name="north_goer">
    <cylinder radius="0.4" length="0.6"/>
    <formula x="-1.5" y="-4 + 0.6*t" z="0.3">
      <max_speed translational="0.6" rotational="0"/>
    </formula>
  </obstacle>
  <obstacle name="south_goer">
    <cylinder radius="0.4" length="0.6"/>
    <formula x="1.5" y="4 - 0.6*t" z="0.3">
      <max_speed translational="0.6" rotational="0"/>
    </formula>
  </obstacle>
  <obstacle name="west_goer">
    <cylinder radius="0.4" length="0.6"/>
    <formula x="5 - 0.5*t" y="0.6" z="0.3">
      <max_speed translational="0.5" rotational="0"/>
    </formula>
  </obstacle>
  <obstacle name="post_a">
    <cylinder radius="0.3" length="1"/>
    <pose x="0" y="-0.5" z="0.5"/>
  </obstacle>
  <obstacle name="post_b">
    <cylinder radius="0.3" length="1"/>
    <pose x="2.8" y="0.3" z="0.5"/>
  </obstacle>

  <task name="cross">
    <start t="0" q="-4 0" velocity="0.5 0"/>
    <goal t="30" q="4 0"/>
  </task>
</scene>
