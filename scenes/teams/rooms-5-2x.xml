<?xml version="1.0" encoding="UTF-8"?>
<!--
  Seed 001, section 4.2: the variant of Fig. 4 with five rooms on each side, 2 m rooms 6 m deep off a 30 m x 4 m hallway.
  Seed 001's environments at twice the scale of the narrow file next to it (rooms-5.xml): every length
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

  Seed 001, section 4.2: "a variant of the environment depicted in Figure 4 with five corridors
  on both sides", rebuilt. Chosen here: as rooms.xml (hallway 2 m wide, dead-end corridors 1 m
  wide and 3 m deep), the hallway 15 m long and five corridors on each side, at
  x = -6, -3, 0, 3, 6 m.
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
  The team: five robots, two of them crossing into rooms the others leave.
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
      <limit lower="-15" upper="15" effort="100" velocity="1" acceleration="1"/>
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
      <limit lower="-15" upper="15" effort="100" velocity="1" acceleration="1"/>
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
      <limit lower="-15" upper="15" effort="100" velocity="1" acceleration="1"/>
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
      <limit lower="-15" upper="15" effort="100" velocity="1" acceleration="1"/>
    </joint>
    <joint name="y" type="prismatic" parent="carriage" child="disk">
      <origin rpy="-90 0 0"/>
      <limit lower="-8" upper="8" effort="100" velocity="1" acceleration="1"/>
    </joint>
  </robot>
  <robot name="r5">
    <origin xyz="0 0 0.3"/>
    <link name="base"/>
    <link name="carriage"/>
    <link name="disk">
      <sphere radius="0.3"/>
      <inertial mass="10" inertia="0.36 0 0 0.36 0 0.36"/>
    </link>
    <joint name="x" type="prismatic" parent="base" child="carriage">
      <origin rpy="0 90 0"/>
      <limit lower="-15" upper="15" effort="100" velocity="1" acceleration="1"/>
    </joint>
    <joint name="y" type="prismatic" parent="carriage" child="disk">
      <origin rpy="-90 0 0"/>
      <limit lower="-8" upper="8" effort="100" velocity="1" acceleration="1"/>
    </joint>
  </robot>
  <obstacle name="wall_south">
    <box size="30.6 0.3 0.6"/>
    <pose x="0" y="-8.15" z="0.3"/>
  </obstacle>
  <obstacle name="wall_north">
    <box size="30.6 0.3 0.6"/>
    <pose x="0" y="8.15" z="0.3"/>
  </obstacle>
  <obstacle name="wall_west">
    <box size="0.3 16 0.6"/>
    <pose x="-15.15" y="0" z="0.3"/>
  </obstacle>
  <obstacle name="wall_east">
    <box size="0.3 16 0.6"/>
    <pose x="15.15" y="0" z="0.3"/>
  </obstacle>
  <obstacle name="block1">
    <box size="2 6 0.6"/>
    <pose x="-14" y="-5" z="0.3"/>
  </obstacle>
  <obstacle name="block2">
    <box size="2 6 0.6"/>
    <pose x="-14" y="5" z="0.3"/>
  </obstacle>
  <obstacle name="block3">
    <box size="4 6 0.6"/>
    <pose x="-9" y="-5" z="0.3"/>
  </obstacle>
  <obstacle name="block4">
    <box size="4 6 0.6"/>
    <pose x="-9" y="5" z="0.3"/>
  </obstacle>
  <obstacle name="block5">
    <box size="4 6 0.6"/>
    <pose x="-3" y="-5" z="0.3"/>
  </obstacle>
  <obstacle name="block6">
    <box size="4 6 0.6"/>
    <pose x="-3" y="5" z="0.3"/>
  </obstacle>
  <obstacle name="block7">
    <box size="4 6 0.6"/>
    <pose x="3" y="-5" z="0.3"/>
  </obstacle>
  <obstacle name="block8">
    <box size="4 6 0.6"/>
    <pose x="3" y="5" z="0.3"/>
  </obstacle>
  <obstacle name="block9">
    <box size="4 6 0.6"/>
    <pose x="9" y="-5" z="0.3"/>
  </obstacle>
  <obstacle name="block10">
    <box size="4 6 0.6"/>
    <pose x="9" y="5" z="0.3"/>
  </obstacle>
  <obstacle name="block11">
    <box size="2 6 0.6"/>
    <pose x="14" y="-5" z="0.3"/>
  </obstacle>
  <obstacle name="block12">
    <box size="2 6 0.6"/>
    <pose x="14" y="5" z="0.3"/>
  </obstacle>
  <task name="r1_task" robot="r1">
    <start t="0" q="-12 6"/>
    <goal t="58.5" q="6 -6"/>
  </task>
  <task name="r2_task" robot="r2">
    <start t="0" q="6 -4"/>
    <goal t="50.5" q="-12 4"/>
  </task>
  <task name="r3_task" robot="r3">
    <start t="0" q="0 -6"/>
    <goal t="28" q="0 6"/>
  </task>
  <task name="r4_task" robot="r4">
    <start t="0" q="12 6"/>
    <goal t="55.5" q="-6 6"/>
  </task>
  <task name="r5_task" robot="r5">
    <start t="0" q="-6 -6"/>
    <goal t="55.5" q="12 -6"/>
  </task>
</scene>
