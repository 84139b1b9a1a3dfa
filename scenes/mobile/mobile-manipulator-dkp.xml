<?xml version="1.0" encoding="UTF-8"?>
<!--
  A mobile manipulator: a planar base (x, y, heading; <planar_base>, issue 16) carrying a
  three-joint arm, driven by DKP past a table while a person-sized cylinder walks across.

  The base is a cylinder of radius 0.35 m, 0.3 m high, at most 0.8 m/s and 0.8 m/s^2 in norm,
  turning at most 90 deg/s. The arm (turret about the vertical, shoulder and elbow about
  horizontal axes; links of 0.35 m and 0.3 m) is carried folded up over the base: DKP plans the
  base's translation (seed 002 is for flat robots) and holds every other dimension - heading
  and arm - at its start value, which the goal repeats. Reaching over the table while driving
  would need the base-point planner to move the arm too (it needs rest at both ends):
  mobile-manipulator.xml does that.
  The person: a cylinder of radius 0.3 m, 1.8 m tall, walking from (1, -3) north at 0.7 m/s.
  The table: 1.2 m x 0.8 m, 0.75 m high, at (0, 1.2).
-->
<scene>
  <units length="m" angle="deg"/>
  <parameters planner="dkp" dkp_mode="optimal"/>

  <robot name="mm">
    <link name="world_base"/>
    <link name="carriage_x"/>
    <link name="carriage_y"/>
    <link name="platform">
      <cylinder radius="0.35" length="0.3" xyz="0 0 0.15"/>
      <inertial mass="40" com="0 0 0.15" inertia="1.5 0 0 1.5 0 2.4"/>
    </link>
    <link name="turret">
      <cylinder radius="0.08" length="0.1" xyz="0 0 0.05"/>
      <inertial mass="2" com="0 0 0.05" inertia="0.005 0 0 0.005 0 0.006"/>
    </link>
    <link name="upper_arm">
      <box size="0.35 0.06 0.06" xyz="0.175 0 0"/>
      <inertial mass="2" com="0.175 0 0" inertia="0.001 0 0 0.021 0 0.021"/>
    </link>
    <link name="forearm">
      <box size="0.3 0.05 0.05" xyz="0.15 0 0"/>
      <inertial mass="1" com="0.15 0 0" inertia="0.0005 0 0 0.0078 0 0.0078"/>
    </link>
    <joint name="x" type="prismatic" parent="world_base" child="carriage_x">
      <origin rpy="0 90 0"/>
      <limit lower="-5" upper="5" effort="2000" velocity="1" acceleration="1"/>
    </joint>
    <joint name="y" type="prismatic" parent="carriage_x" child="carriage_y">
      <origin rpy="-90 0 0"/>
      <limit lower="-4" upper="4" effort="2000" velocity="1" acceleration="1"/>
    </joint>
    <!-- carriage_y's x axis is the world's down: turning by -90 deg about its y sets z up -->
    <joint name="heading" type="revolute" parent="carriage_y" child="platform">
      <origin rpy="0 -90 0"/>
      <limit lower="-180" upper="180" effort="500" velocity="90" acceleration="180"/>
    </joint>
    <joint name="turret" type="revolute" parent="platform" child="turret">
      <origin xyz="0 0 0.3"/>
      <limit lower="-180" upper="180" effort="50" velocity="90" acceleration="180"/>
    </joint>
    <joint name="shoulder" type="revolute" parent="turret" child="upper_arm">
      <origin xyz="0 0 0.1" rpy="90 0 0"/>
      <limit lower="-10" upper="190" effort="60" velocity="90" acceleration="180"/>
    </joint>
    <joint name="elbow" type="revolute" parent="upper_arm" child="forearm">
      <origin xyz="0.35 0 0"/>
      <limit lower="-170" upper="170" effort="30" velocity="90" acceleration="180"/>
    </joint>
    <planar_base x="x" y="y" heading="heading" max_speed="0.8" max_acceleration="0.8" max_turn_rate="90"/>
  </robot>

  <obstacle name="table">
    <box size="1.2 0.8 0.75"/>
    <pose x="0" y="1.2" z="0.375"/>
  </obstacle>
  <obstacle name="person">
    <cylinder radius="0.3" length="1.8"/>
    <formula x="1" y="-3 + 0.7*t" z="0.9">
      <max_speed translational="0.7" rotational="0"/>
    </formula>
  </obstacle>

  <task name="drive_past">
    <!-- arm folded: shoulder up 80 deg, elbow back -150 deg -->
    <start t="0" q="-3.5 0.3 0 0 80 -150"/>
    <goal t="30" q="3.5 0.5 0 0 80 -150"/>
  </task>
</scene>
