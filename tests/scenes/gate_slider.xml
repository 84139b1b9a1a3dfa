<?xml version="1.0" encoding="UTF-8"?>
<!--
  Issue 17's 1-dof case for the earliest arrival: a carriage slides up a vertical rail (x, 0 to
  1.6 m, 1 m/s, 2 m/s²) to z = 1 m, where a gate stands until it slides aside between t = 4 s
  and t = 5 s (x = clamp(t − 4, 0, 1) m). The limits alone allow arrival 1.5 s after the start;
  the gate makes the earliest arrival about 4.3 s. The goal time is free.
-->
<scene>
  <units length="m" angle="deg"/>
  <gravity xyz="0 0 0"/>
  <parameters precision="0.01" step_size_prismatic="0.05" step_size_time="0.1" max_random="0"/>
  <robot name="slider">
    <link name="rail">
      <box size="0.05 0.05 0.05" xyz="0 0 -0.2"/>
    </link>
    <link name="carriage">
      <box size="0.1 0.1 0.1"/>
      <inertial mass="1" com="0 0 0" inertia="0.001667 0 0 0.001667 0 0.001667"/>
    </link>
    <joint name="z" type="prismatic" parent="rail" child="carriage">
      <limit lower="0" upper="1.6" effort="100" velocity="1" acceleration="2"/>
    </joint>
  </robot>
  <obstacle name="gate">
    <box size="0.3 0.3 0.05"/>
    <formula x="clamp(t-4, 0, 1)" z="1">
      <max_speed translational="1" rotational="0"/>
    </formula>
  </obstacle>
  <task name="up" robot="slider">
    <start t="0" q="0"/>
    <goal t="free" q="1"/>
  </task>
</scene>
