<?xml version="1.0" encoding="UTF-8"?>
<!--
  Seed 001, Fig. 7: the cyclic corridor environment, 2 m corridors (a 24 m x 16 m floor).
  Seed 001's environments at twice the scale of the narrow file next to it (cyclic-corridor.xml): every length
  of the floor in x and y doubled (corridors, rooms, hallway, blocks, joint limits, the team's
  starts and goals), the walls still 0.3 m thick and 0.6 m high. Why: in the narrow files a
  corridor is 1 m wide, so two disks of radius 0.3 m cannot pass each other in it and a goal in a
  corridor blocks every path along it; seed 001's robots pass each other in its corridors
  (Figs. 4, 7 read as office floors: corridors and rooms about 2 m wide). Here every corridor and
  room is 2 m wide (0.7 m to spare on each side of a disk, more than the 1.2 m conflict distance
  between two centres needs), the rooms' hallway 4 m. The paper gives no scale (only figures),
  so 2x is a choice, the smallest integer scale at which two disks pass in every corridor; it is
  the floor tools/bench-teams runs seed 001's experiments on (README, "Seed 001's experiments").
  Unchanged: the disks (radius 0.3 m, two prismatic joints x, y, 1 m/s and 1 m/s² per axis), the
  conflict distance (seed 001's 1.2 m between robot centres, 0.6 m between the disks' surfaces:
  tvplan plan's option conflict-distance), the goal-time rule (2·d/v + 4 s rounded up to 0.5 s,
  d the shortest corridor path; teams_bench's option goal-times prints it: the tasks below have
  it) and the planner parameters (p = 0.1 m, prismatic step size 0.25 m, time step 0.5 s).
  The narrow file's description, at half these lengths:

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
      <limit lower="-12" upper="12" effort="100" velocity="1" acceleration="1"/>
    </joint>
    <joint name="y" type="prismatic" parent="carriage" child="disk">
      <origin rpy="-90 0 0"/>
      <limit lower="-8" upper="8" effort="100" velocity="1" acceleration="1"/>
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
      <limit lower="-12" upper="12" effort="100" velocity="1" acceleration="1"/>
    </joint>
    <joint name="y" type="prismatic" parent="carriage" child="disk">
      <origin rpy="-90 0 0"/>
      <limit lower="-8" upper="8" effort="100" velocity="1" acceleration="1"/>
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
      <limit lower="-12" upper="12" effort="100" velocity="1" acceleration="1"/>
    </joint>
    <joint name="y" type="prismatic" parent="carriage" child="disk">
      <origin rpy="-90 0 0"/>
      <limit lower="-8" upper="8" effort="100" velocity="1" acceleration="1"/>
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
      <limit lower="-12" upper="12" effort="100" velocity="1" acceleration="1"/>
    </joint>
    <joint name="y" type="prismatic" parent="carriage" child="disk">
      <origin rpy="-90 0 0"/>
      <limit lower="-8" upper="8" effort="100" velocity="1" acceleration="1"/>
    </joint>
  </robot>
  <obstacle name="wall_south">
    <box size="24.6 0.3 0.6"/>
    <pose x="0" y="-8.15" z="0.3"/>
  </obstacle>
  <obstacle name="wall_north">
    <box size="24.6 0.3 0.6"/>
    <pose x="0" y="8.15" z="0.3"/>
  </obstacle>
  <obstacle name="wall_west">
    <box size="0.3 16 0.6"/>
    <pose x="-12.15" y="0" z="0.3"/>
  </obstacle>
  <obstacle name="wall_east">
    <box size="0.3 16 0.6"/>
    <pose x="12.15" y="0" z="0.3"/>
  </obstacle>
  <obstacle name="block1">
    <box size="9 12 0.6"/>
    <pose x="-5.5" y="0" z="0.3"/>
  </obstacle>
  <obstacle name="block2">
    <box size="9 12 0.6"/>
    <pose x="5.5" y="0" z="0.3"/>
  </obstacle>
  <task name="r1_task" robot="r1">
    <start t="0" q="0 6"/>
    <goal t="26" q="0 -5"/>
  </task>
  <task name="r2_task" robot="r2">
    <start t="0" q="-5 -7"/>
    <goal t="32" q="9 -7"/>
  </task>
  <task name="r3_task" robot="r3">
    <start t="0" q="-10 7"/>
    <goal t="44.5" q="10 7"/>
  </task>
  <task name="r4_task" robot="r4">
    <start t="0" q="4 -7"/>
    <goal t="18" q="11 -7"/>
  </task>
</scene>
