<?xml version="1.0" encoding="UTF-8"?>
<!--
  Seed 001, section 4.4 and Fig. 11: "a team of 30 robots in an unstructured environment",
  rebuilt for the hill climb of tools/bench-teams (its option improve-scene). The paper shows it only as a
  figure. Chosen here: a 20 m x 14 m floor, walled, with eight free-standing blocks of 1.5 m to
  3 m scattered over it (no corridors: robots can pass each other almost anywhere), so that 30
  robots 1.2 m apart (seed 001's conflict distance between centres) fit with room to move.
  The disk robot is that of the corridor scenes (radius 0.3 m, two prismatic joints x, y, at
  most 1 m/s and 1 m/s² along each); the bench copies it for every robot of an instance and
  draws starts, goals and goal times by its rule. The one task here is for `tvplan` to run on.
  Planner parameters as in the corridor scenes (precision p = 0.1 m, prismatic step size
  0.25 m, time step 0.5 s).
-->
<scene>
  <units length="m" angle="deg"/>
  <parameters precision="0.1" step_size_prismatic="0.25" step_size_time="0.5"/>
  <robot name="r1">
    <origin xyz="0 0 0.3"/>
    <link name="base"/>
    <link name="carriage"/>
    <link name="disk">
      <sphere radius="0.3"/>
      <inertial mass="10" inertia="0.36 0 0 0.36 0 0.36"/>
    </link>
    <joint name="x" type="prismatic" parent="base" child="carriage">
      <origin rpy="0 90 0"/>
      <limit lower="-10" upper="10" effort="100" velocity="1" acceleration="1"/>
    </joint>
    <joint name="y" type="prismatic" parent="carriage" child="disk">
      <origin rpy="-90 0 0"/>
      <limit lower="-7" upper="7" effort="100" velocity="1" acceleration="1"/>
    </joint>
  </robot>
  <obstacle name="wall_south">
    <box size="20.6 0.3 0.6"/>
    <pose x="0" y="-7.15" z="0.3"/>
  </obstacle>
  <obstacle name="wall_north">
    <box size="20.6 0.3 0.6"/>
    <pose x="0" y="7.15" z="0.3"/>
  </obstacle>
  <obstacle name="wall_west">
    <box size="0.3 14 0.6"/>
    <pose x="-10.15" y="0" z="0.3"/>
  </obstacle>
  <obstacle name="wall_east">
    <box size="0.3 14 0.6"/>
    <pose x="10.15" y="0" z="0.3"/>
  </obstacle>
  <obstacle name="block1">
    <box size="2 1.5 0.6"/>
    <pose x="-6.5" y="3.5" z="0.3"/>
  </obstacle>
  <obstacle name="block2">
    <box size="1.5 3 0.6"/>
    <pose x="-2" y="4" z="0.3"/>
  </obstacle>
  <obstacle name="block3">
    <box size="3 1.5 0.6"/>
    <pose x="4" y="3.5" z="0.3"/>
  </obstacle>
  <obstacle name="block4">
    <box size="1.5 1.5 0.6"/>
    <pose x="7.5" y="0.5" z="0.3"/>
  </obstacle>
  <obstacle name="block5">
    <box size="2 2 0.6"/>
    <pose x="-6" y="-2.5" z="0.3"/>
  </obstacle>
  <obstacle name="block6">
    <box size="1.5 1.5 0.6"/>
    <pose x="-1.5" y="-0.5" z="0.3"/>
  </obstacle>
  <obstacle name="block7">
    <box size="2.5 1.5 0.6"/>
    <pose x="2.5" y="-3.5" z="0.3"/>
  </obstacle>
  <obstacle name="block8">
    <box size="1.5 2 0.6"/>
    <pose x="6.5" y="-4.5" z="0.3"/>
  </obstacle>
  <task name="r1_task" robot="r1">
    <start t="0" q="-8 -5"/>
    <goal t="42" q="8 5"/>
  </task>
</scene>
