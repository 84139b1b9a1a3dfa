<?xml version="1.0" encoding="UTF-8"?>
<!--
  Issue 17, item 6: a pick-and-place with a via point, in the cell of the dissertation's
  industrial loading experiment (section 9.2.2; scenes/thesis/industrial-loading.xml explains
  the cell, the robot and what was reconstructed). The robot starts in a raised home pose,
  picks the workpiece on table one (the via: the gripper 6 cm above the part, at rest, some
  time between 10 s and 20 s: the earliest the planner can prove is taken) and places it on
  the plate at the transport place at t = 45 s, when the conveyor has brought the plate there.
-->
<scene>
  <units length="cm" angle="deg"/>
  <gravity xyz="0 0 -981"/>
  <parameters trajectory_type="bang_bang_path" precision="5" step_size_revolute="10" epsilon="1e-8"
              search="bottom_up" max_random="0"/>
  <robot name="industrial6">
    <link name="L0">
      <box size="20 20 30" xyz="0 0 15"/>
    </link>
    <link name="L1">
      <box size="16 28 16"/>
      <inertial density="450"/>
    </link>
    <link name="L2">
      <box size="32.5 15 31" xyz="14.25 0 8"/>
      <inertial density="450"/>
    </link>
    <link name="L3">
      <box size="12 34 12" xyz="0 11 0"/>
      <inertial density="450"/>
    </link>
    <link name="L4">
      <box size="6 6 26" xyz="0 0 -13"/>
      <inertial density="450"/>
    </link>
    <link name="L5">
      <box size="6 3 6"/>
      <inertial density="450"/>
    </link>
    <link name="L6">
      <box size="24 6 17" xyz="0 0 12.5"/>
      <inertial density="450"/>
    </link>
    <joint name="J1" type="revolute" parent="L0" child="L1">
      <origin xyz="0 0 40"/>
      <limit lower="-170" upper="170" effort="0.5"/>
    </joint>
    <joint name="J2" type="revolute" parent="L1" child="L2">
      <dh alpha="-90"/>
      <limit lower="-135" upper="135" effort="50"/>
    </joint>
    <joint name="J3" type="revolute" parent="L2" child="L3">
      <dh a="25" d="16"/>
      <limit lower="-135" upper="135" effort="50"/>
    </joint>
    <joint name="J4" type="revolute" parent="L3" child="L4">
      <dh alpha="-90" d="54"/>
      <limit lower="-170" upper="170" effort="5"/>
    </joint>
    <joint name="J5" type="revolute" parent="L4" child="L5">
      <dh alpha="90"/>
      <limit lower="-120" upper="120" effort="5"/>
    </joint>
    <joint name="J6" type="revolute" parent="L5" child="L6">
      <dh alpha="-90"/>
      <limit lower="-180" upper="180" effort="0.5"/>
    </joint>
    <self_collision>
      <exclude link1="L4" link2="L6"/>
    </self_collision>
  </robot>
  <obstacle name="table-one">
    <box size="40 40 25" xyz="30 -55 12.5"/>
  </obstacle>
  <obstacle name="table-two">
    <box size="40 40 25" xyz="30 55 12.5"/>
  </obstacle>
  <obstacle name="machine">
    <box size="50 80 100" xyz="105 0 50"/>
  </obstacle>
  <obstacle name="conveyor">
    <box size="85 24 30" xyz="77.5 0 15"/>
  </obstacle>
  <obstacle name="fence-one">
    <box size="30 3 60" xyz="50 -22 30"/>
  </obstacle>
  <obstacle name="fence-two">
    <box size="30 3 60" xyz="50 22 30"/>
  </obstacle>
  <obstacle name="plate">
    <box size="20 20 2" xyz="0 0 31"/>
    <keyframes>
      <keyframe t="0" x="100"/>
      <keyframe t="30" x="50"/>
      <keyframe t="60" x="50"/>
      <keyframe t="80" x="100"/>
      <keyframe t="90" x="100"/>
      <keyframe t="110" x="50"/>
    </keyframes>
  </obstacle>
  <task name="pick-and-place">
    <start t="0" q="-47 -100 -20 0 80 90"/>
    <via t_min="10" t_max="20" q="-76.2 -71.7 -5.8 0 77.5 90"/>
    <goal t="45" q="-18.7 -104.8 20.3 0 84.5 90"/>
  </task>
</scene>
