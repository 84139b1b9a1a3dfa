<?xml version="1.0" encoding="UTF-8"?>
<!--
  A mobile manipulator: a planar base (x, y, heading; <planar_base>, issue 16) carrying a
  three-joint arm, planned by the base-point planner: the base drives to the table while a
  person walks across its lane, and the arm unfolds to reach over the table top
  (mobile-manipulator-dkp.xml is the DKP variant, arm held folded).

  The base is a cylinder of radius 0.35 m, 0.3 m high, at most 0.8 m/s and 0.8 m/s^2 in norm
  (rated as norms, planar_base_rating.h), turning at most 90 deg/s. The arm: turret about the
  vertical, shoulder and elbow about horizontal axes; links of 0.35 m and 0.3 m, shoulder 0.4 m
  above the floor. The person: a cylinder of radius 0.3 m, 1.8 m tall, walking north from
  (-2.2, -3) at 0.7 m/s, through the base's lane y = 0.3 near t = 4.7 s. The table: 1.2 m x
  0.8 m, 0.45 m high, at (0, 1.2). At the goal the base rests at (0, 0.3) facing east, the arm
  turned north (turret 90 deg) with the shoulder 30 deg up and the forearm level: the hand is
  0.6 m north of the base, 0.1 m inside the table's edge, the forearm's underside 0.1 m above the top.
  The plan (tvplan plan, 0.07 s): the base creeps 0.14 m in the first 4.7 s while the person
  crosses in front of it, then drives on, the arm unfolding on the way, and reaches at t = 14 s.
-->
<scene>
  <units length="m" angle="deg"/>
  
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
    <box size="1.2 0.8 0.45"/>
    <pose x="0" y="1.2" z="0.225"/>
  </obstacle>
  <obstacle name="person">
    <cylinder radius="0.3" length="1.8"/>
    <formula x="-2.2" y="-3 + 0.7*t" z="0.9">
      <max_speed translational="0.7" rotational="0"/>
    </formula>
  </obstacle>

  <task name="reach_over_table">
    <!-- start: arm folded (shoulder up 80 deg, elbow back -150 deg); goal: reaching north over the table -->
    <start t="0" q="-3.5 0.3 0 0 80 -150"/>
    <goal t="14" q="0 0.3 0 90 30 -30"/>
  </task>
</scene>
