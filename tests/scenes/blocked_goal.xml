<?xml version="1.0" encoding="UTF-8"?>
<!--
  Unsolvable on purpose: a 1-dof slider (prismatic joint along world x) must get from x = -0.5 m
  to x = +0.5 m, but a static wall stands between them for the whole interval. Start and goal
  are free, so the scene is valid; no trajectory exists, and the planner must end "not
  solved" (exit 1) after its random moves, without crashing.
-->
<scene>
  <units length="m" angle="rad"/>
  <parameters precision="0.01" step_size_prismatic="0.05" max_random="2" random_set="3"/>
  <robot name="slider">
    <origin rpy="0 1.5707963267948966 0"/>
    <link name="rail"/>
    <link name="carriage">
      <box size="0.1 0.1 0.1"/>
      <inertial mass="1" com="0 0 0" inertia="0.001667 0 0 0.001667 0 0.001667"/>
    </link>
    <joint name="x" type="prismatic" parent="rail" child="carriage">
      <limit lower="-0.6" upper="0.6" effort="100" velocity="2"/>
    </joint>
  </robot>
  <obstacle name="wall">
    <box size="0.05 1 1"/>
  </obstacle>
  <task name="cross_the_wall" robot="slider">
    <start t="0" q="-0.5"/>
    <goal t="2" q="0.5"/>
  </task>
</scene>
