<?xml version="1.0" encoding="UTF-8"?>
<!--
  Seed 001, Fig. 4 (and Figs. 1, 2): the non-cyclic corridor environment, rebuilt: a hallway
  with rooms off it. The paper shows it only as a figure. Chosen here: a hallway 14 m long and
  2 m wide (two robots pass each other in it) along y = 0, and three dead-end corridors ("rooms")
  on each side, 1 m wide (too narrow for two robots to pass) and 3 m deep, at x = -4.5, 0, 4.5 m.
  Planar disk robots as in seed 001's experiments, each a disk of radius 0.3 m (about the
  robots Albert and Ludwig of Fig. 5) on two prismatic joints x, y, at most 1 m/s and 1 m/s²
  along each, resting at its start at t = 0 s and at its goal from its own goal time on.
  Conflict distance: seed 001's 1.2 m between robot centres (section 2.2) is 0.6 m between the
  disks' surfaces, the value of tvplan plan's option conflict-distance (tools/bench-teams uses it).
  Goal times by the rule of tools/bench-teams: 2·d/v + 4 s rounded up to 0.5 s, d the length
  of the shortest corridor path between start and goal (v = 1 m/s; teams_bench's option goal-times
  prints it): generous, so that a robot
  can wait in a room or in the hallway for others to pass.
  Planner parameters: precision p = 0.1 m (half of the 0.2 m clearance a disk has on each side
  of a 1 m corridor; with the default 0.01 m one robot's plan took 38 s on this machine, with
  0.1 m 6.5 s, both under load), prismatic step size 0.25 m, time step 0.5 s.
  The team: Fig. 1's situation twice over: r1 must leave its room before r2, whose goal lies in
  that room's door, arrives; r3 and r4 swap rooms across the hallway.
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
      <limit lower="-7" upper="7" effort="100" velocity="1" acceleration="1"/>
    </joint>
    <joint name="y" type="prismatic" parent="carriage" child="disk">
      <origin rpy="-90 0 0"/>
      <limit lower="-4" upper="4" effort="100" velocity="1" acceleration="1"/>
    </joint>
  </robot>
  <robot name="r2">
    <origin xyz="0 0 0.3"/>
    <link name="base"/>
    <link name="carriage"/>
    <link name="disk">
      <sphere radius="0.3"/>
      <inertial mass="10" inertia="0.36 0 0 0.36 0 0.36"/>
    </link>
    <joint name="x" type="prismatic" parent="base" child="carriage">
      <origin rpy="0 90 0"/>
      <limit lower="-7" upper="7" effort="100" velocity="1" acceleration="1"/>
    </joint>
    <joint name="y" type="prismatic" parent="carriage" child="disk">
      <origin rpy="-90 0 0"/>
      <limit lower="-4" upper="4" effort="100" velocity="1" acceleration="1"/>
    </joint>
  </robot>
  <robot name="r3">
    <origin xyz="0 0 0.3"/>
    <link name="base"/>
    <link name="carriage"/>
    <link name="disk">
      <sphere radius="0.3"/>
      <inertial mass="10" inertia="0.36 0 0 0.36 0 0.36"/>
    </link>
    <joint name="x" type="prismatic" parent="base" child="carriage">
      <origin rpy="0 90 0"/>
      <limit lower="-7" upper="7" effort="100" velocity="1" acceleration="1"/>
    </joint>
    <joint name="y" type="prismatic" parent="carriage" child="disk">
      <origin rpy="-90 0 0"/>
      <limit lower="-4" upper="4" effort="100" velocity="1" acceleration="1"/>
    </joint>
  </robot>
  <robot name="r4">
    <origin xyz="0 0 0.3"/>
    <link name="base"/>
    <link name="carriage"/>
    <link name="disk">
      <sphere radius="0.3"/>
      <inertial mass="10" inertia="0.36 0 0 0.36 0 0.36"/>
    </link>
    <joint name="x" type="prismatic" parent="base" child="carriage">
      <origin rpy="0 90 0"/>
      <limit lower="-7" upper="7" effort="100" velocity="1" acceleration="1"/>
    </joint>
    <joint name="y" type="prismatic" parent="carriage" child="disk">
      <origin rpy="-90 0 0"/>
      <limit lower="-4" upper="4" effort="100" velocity="1" acceleration="1"/>
    </joint>
  </robot>
  <obstacle name="wall_south">
    <box size="14.6 0.3 0.6"/>
    <pose x="0" y="-4.15" z="0.3"/>
  </obstacle>
  <obstacle name="wall_north">
    <box size="14.6 0.3 0.6"/>
    <pose x="0" y="4.15" z="0.3"/>
  </obstacle>
  <obstacle name="wall_west">
    <box size="0.3 8 0.6"/>
    <pose x="-7.15" y="0" z="0.3"/>
  </obstacle>
  <obstacle name="wall_east">
    <box size="0.3 8 0.6"/>
    <pose x="7.15" y="0" z="0.3"/>
  </obstacle>
  <obstacle name="block1">
    <box size="2 3 0.6"/>
    <pose x="-6" y="-2.5" z="0.3"/>
  </obstacle>
  <obstacle name="block2">
    <box size="2 3 0.6"/>
    <pose x="-6" y="2.5" z="0.3"/>
  </obstacle>
  <obstacle name="block3">
    <box size="3.5 3 0.6"/>
    <pose x="-2.25" y="-2.5" z="0.3"/>
  </obstacle>
  <obstacle name="block4">
    <box size="3.5 3 0.6"/>
    <pose x="-2.25" y="2.5" z="0.3"/>
  </obstacle>
  <obstacle name="block5">
    <box size="3.5 3 0.6"/>
    <pose x="2.25" y="-2.5" z="0.3"/>
  </obstacle>
  <obstacle name="block6">
    <box size="3.5 3 0.6"/>
    <pose x="2.25" y="2.5" z="0.3"/>
  </obstacle>
  <obstacle name="block7">
    <box size="2 3 0.6"/>
    <pose x="6" y="-2.5" z="0.3"/>
  </obstacle>
  <obstacle name="block8">
    <box size="2 3 0.6"/>
    <pose x="6" y="2.5" z="0.3"/>
  </obstacle>
  <task name="r1_task" robot="r1">
    <start t="0" q="0 3"/>
    <goal t="23" q="4.5 -3"/>
  </task>
  <task name="r2_task" robot="r2">
    <start t="0" q="-4.5 -3"/>
    <goal t="20" q="0 1.5"/>
  </task>
  <task name="r3_task" robot="r3">
    <start t="0" q="-4.5 3"/>
    <goal t="31" q="4.5 3"/>
  </task>
  <task name="r4_task" robot="r4">
    <start t="0" q="4.5 2"/>
    <goal t="28" q="-4.5 -2"/>
  </task>
</scene>
