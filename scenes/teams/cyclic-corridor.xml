<?xml version="1.0" encoding="UTF-8"?>
<!--
  Seed 001, Fig. 7: the cyclic corridor environment, rebuilt. The paper shows it only as a
  figure: a corridor that closes into cycles, so that a robot can go round another instead of
  waiting. Chosen here: a 12 m x 8 m floor whose corridors, 1 m wide (too narrow for two robots
  to pass), run round its border and across its middle (x = 0), leaving two cycles around two
  4.5 m x 6 m blocks.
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
  The team: r3 crosses the north end of the middle corridor where r1 starts (r1 must leave
  first); r1 comes down the middle corridor to a goal 1 m from the south corridor that r2 runs
  along (a first r2 came down the west corridor and round the corner: its plan, alone, stalled
  with the straight line through the block) to a goal 1 m short of r4's, and r4 starts on r2's path: r4 must go first (in the file's
  order the revised rule makes r2 go round r4 at rest at its start, and the corridor is too
  narrow for that).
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
      <limit lower="-6" upper="6" effort="100" velocity="1" acceleration="1"/>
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
      <limit lower="-6" upper="6" effort="100" velocity="1" acceleration="1"/>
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
      <limit lower="-6" upper="6" effort="100" velocity="1" acceleration="1"/>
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
      <limit lower="-6" upper="6" effort="100" velocity="1" acceleration="1"/>
    </joint>
    <joint name="y" type="prismatic" parent="carriage" child="disk">
      <origin rpy="-90 0 0"/>
      <limit lower="-4" upper="4" effort="100" velocity="1" acceleration="1"/>
    </joint>
  </robot>
  <obstacle name="wall_south">
    <box size="12.6 0.3 0.6"/>
    <pose x="0" y="-4.15" z="0.3"/>
  </obstacle>
  <obstacle name="wall_north">
    <box size="12.6 0.3 0.6"/>
    <pose x="0" y="4.15" z="0.3"/>
  </obstacle>
  <obstacle name="wall_west">
    <box size="0.3 8 0.6"/>
    <pose x="-6.15" y="0" z="0.3"/>
  </obstacle>
  <obstacle name="wall_east">
    <box size="0.3 8 0.6"/>
    <pose x="6.15" y="0" z="0.3"/>
  </obstacle>
  <obstacle name="block1">
    <box size="4.5 6 0.6"/>
    <pose x="-2.75" y="0" z="0.3"/>
  </obstacle>
  <obstacle name="block2">
    <box size="4.5 6 0.6"/>
    <pose x="2.75" y="0" z="0.3"/>
  </obstacle>
  <task name="r1_task" robot="r1">
    <start t="0" q="0 3"/>
    <goal t="15" q="0 -2.5"/>
  </task>
  <task name="r2_task" robot="r2">
    <start t="0" q="-2.5 -3.5"/>
    <goal t="18" q="4.5 -3.5"/>
  </task>
  <task name="r3_task" robot="r3">
    <start t="0" q="-5 3.5"/>
    <goal t="24" q="5 3.5"/>
  </task>
  <task name="r4_task" robot="r4">
    <start t="0" q="2 -3.5"/>
    <goal t="11.5" q="5.5 -3.5"/>
  </task>
</scene>
