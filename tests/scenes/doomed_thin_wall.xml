<?xml version="1.0" encoding="UTF-8"?>
<!--
  Issue 21's case of a doomed start that only the phase-space proof shows (verify/phase_reach.h):
  doomed_wall.xml with a wall 2 cm thick (not 10 cm) and an arm of 0.005 N·m (|q̈| ≤ 0.015 rad/s²,
  ±0.068 rad by t = 3 s). The wall sweeps across the arm's line at 0.4 m/s from t ≈ 2.9 s and
  passes over every configuration the arm can reach before the arm can dodge it, but at no one
  time does it cover the whole reach box, so the reach-box proof (verify/doomed.h) fails.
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
      <limit lower="-180" upper="180" effort="0.005"/>
    </joint>
  </robot>
  <obstacle name="wall">
    <box size="0.6 0.02 1"/>
    <formula x="0.6" y="1.2-0.4*t">
      <max_speed translational="0.4" rotational="0"/>
    </formula>
  </obstacle>
  <task name="doomed_thin_wall" robot="arm">
    <start t="0" q="0"/>
    <goal t="6" q="-90"/>
  </task>
</scene>
