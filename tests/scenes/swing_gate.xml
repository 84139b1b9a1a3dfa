<?xml version="1.0" encoding="UTF-8"?>
<!--
  Issue 17's 1-dof case for the schedule lower bound (arrival/schedule_bound.h): an arm 1 m long
  (a 1 x 0.1 x 0.1 m box along x) swings about the vertical from 0 to 90 deg (90 deg/s,
  360 deg/s²). At 45 deg and 0.7 m from the axis a 0.2 m block stands in its way until it rises
  (z = 0.5·clamp(t − 2, 0, 1) m) and clears the arm at about t = 2.3 s. The limits alone allow
  the arrival 1.25 s after the start; the block makes the earliest arrival about 2.7 s.
-->
<scene>
  <units length="m" angle="deg"/>
  <gravity xyz="0 0 0"/>
  <parameters precision="0.01" step_size_revolute="5" step_size_time="0.1" max_random="0"/>
  <robot name="swing">
    <link name="base">
      <cylinder radius="0.05" length="0.05" xyz="0 0 -0.2"/>
    </link>
    <link name="arm">
      <box size="1 0.1 0.1" xyz="0.5 0 0"/>
      <inertial mass="1" com="0.5 0 0" inertia="0.001667 0 0 0.0842 0 0.0842"/>
    </link>
    <joint name="q" type="revolute" parent="base" child="arm">
      <limit lower="-10" upper="100" effort="100" velocity="90" acceleration="360"/>
    </joint>
  </robot>
  <obstacle name="block">
    <box size="0.2 0.2 0.2"/>
    <formula x="0.494975" y="0.494975" z="0.5*clamp(t-2, 0, 1)">
      <max_speed translational="0.5" rotational="0"/>
    </formula>
  </obstacle>
  <task name="swing" robot="swing">
    <start t="0" q="0"/>
    <goal t="free" q="90"/>
  </task>
</scene>
