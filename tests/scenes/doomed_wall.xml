<?xml version="1.0" encoding="UTF-8"?>
<!--
  Issue 21's 1-dof case of a doomed start (verify/doomed.h): an arm 1 m long (a 1 x 0.05 x 0.05 m
  box along x, 1 kg, centre of mass at 0.5 m) turns about the vertical with 0.001 N·m at most.
  A wall 0.1 m thick over x in [0.3, 0.9] m comes down along -y at 0.4 m/s and lies on the arm's
  line at t = 3 s. From rest, 0.001 N·m turns the arm by about 0.001·τ²/(2·0.33) rad: 0.014 rad
  by t = 3 s, 1.4 cm at the tip. Every motion within the limit collides with the wall, so the
  task has no solution. With 10 N·m (doomed_test.cpp changes the limit) the straight trajectory
  to -90 deg is free: the same start is then not doomed.
-->
<scene>
  <units length="m" angle="deg"/>
  <gravity xyz="0 0 -9.81"/>
  <parameters precision="0.01" step_size_revolute="5" step_size_time="0.1" max_random="0"/>
  <robot name="arm">
    <link name="base">
      <cylinder radius="0.02" length="0.05" xyz="0 0 -0.2"/>
    </link>
    <link name="link1">
      <box size="1 0.05 0.05" xyz="0.5 0 0"/>
      <inertial mass="1" com="0.5 0 0" inertia="0.0004167 0 0 0.0835 0 0.0835"/>
    </link>
    <joint name="j1" type="revolute" parent="base" child="link1">
      <limit lower="-180" upper="180" effort="0.001"/>
    </joint>
  </robot>
  <obstacle name="wall">
    <box size="0.6 0.1 1"/>
    <formula x="0.6" y="1.2-0.4*t">
      <max_speed translational="0.4" rotational="0"/>
    </formula>
  </obstacle>
  <task name="doomed" robot="arm">
    <start t="0" q="0"/>
    <goal t="6" q="-90"/>
  </task>
</scene>
