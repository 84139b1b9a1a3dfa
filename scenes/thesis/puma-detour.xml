<?xml version="1.0" encoding="UTF-8"?>
<!--
  Dissertation section 9.2.3 (lines 7241-7785; Figures 9.8-9.11): the static benchmarks of
  [Woern et al. 1998] after [Hwang 1996] for a Puma 260 fixed to the ceiling, used by the
  dissertation to compare with the BB-method and a parallel A* search.

  Given by the text: a 6-joint Puma 260 hung from the ceiling; static obstacles only; the
  travel time of every task is 60 s; the five tasks simple, star, detour, bottleneck, trap;
  torques of joints 2 and 3 along the solutions stay below about 2.5 N m (Figure 9.11).
  The obstacles and the start and goal configurations are shown only in Figures 9.8/9.9,
  which the text does not carry: this task is rebuilt as an analogous one (below).

  Not given, chosen here (the same robot in all five puma-*.xml files):
  - Kinematics: modified (Craig) Denavit-Hartenberg parameters of a Puma with the Puma 260's
    8 in (203.2 mm) upper arm (a2) and forearm (d4), a 60 mm shoulder offset (d3), the
    shoulder 400 mm below the ceiling and 700 mm above the floor. At q = 0 the upper arm is
    horizontal and the forearm and hand point down; a positive j2 lowers the upper arm.
  - Geometry: boxes, cylinders and spheres around the links (column r 60 mm, upper arm
    263 x 60 x 50 mm, forearm 50 x 170 x 50 mm, hand r 18 mm with a 60 x 20 x 30 mm gripper,
    tip 140 mm from the wrist centre). The ceiling itself is not an obstacle.
  - Mass: density 1000 kg/m3 in every moving link (about 3 kg in all; a hollow arm), which
    gives about 2.3-2.7 N m at joint 2 holding the start and goal configurations, as in
    Figure 9.11. Torque limits (not given): j1 5, j2 10, j3 5, j4-j6 1 N m.
  - Joint limits (not given): j1 -160..160, j2 and j3 -135..135, j4 -170..170, j5 -100..100,
    j6 -180..180 deg.

  Task (analogous to Figure 9.8, third row): the hand goes from one side of a 500 mm high
  wall through the robot's axis to the other (140 deg about the axis); a low block stands in
  front of the wall on each side. The direct way (turning j1) runs through a block and the
  wall; the way round goes over them, with the upper arm raised above the shoulder.
  A collision-free trajectory is checked in tests/thesis_scenes_test.cpp.
-->
<scene>
  <units length="mm" angle="deg"/>
  <gravity xyz="0 0 -9810"/>
  <parameters trajectory_type="bang_bang_path" precision="10" step_size_revolute="20" search="bottom_up" max_random="0" epsilon="1e-3"/>
  <robot name="puma260">
    <!-- hung from the ceiling: the base link is the column from the shoulder up to the ceiling -->
    <origin xyz="0 0 700"/>
    <link name="column">
      <cylinder radius="60" length="295" xyz="0 0 252.5"/>
    </link>
    <link name="shoulder">
      <cylinder radius="55" length="160" xyz="0 0 20"/>
      <inertial density="1000"/>
    </link>
    <link name="upper-arm">
      <box size="263 60 50" xyz="101.6 0 60"/>
      <inertial density="1000"/>
    </link>
    <link name="forearm">
      <box size="50 170 50" xyz="0 65 0"/>
      <inertial density="1000"/>
    </link>
    <link name="wrist">
      <cylinder radius="22" length="50" xyz="0 0 -30"/>
      <inertial density="1000"/>
    </link>
    <link name="wrist-bend">
      <sphere radius="22"/>
      <inertial density="1000"/>
    </link>
    <link name="hand">
      <cylinder radius="18" length="80" xyz="0 0 70"/>
      <box size="60 20 30" xyz="0 0 125"/>
      <inertial density="1000"/>
    </link>
    <!-- modified (Craig) Denavit-Hartenberg parameters of a Puma: a2 = d4 = 203.2 mm (8 in) -->
    <joint name="j1" type="revolute" parent="column" child="shoulder">
      <limit lower="-160" upper="160" effort="5"/>
    </joint>
    <joint name="j2" type="revolute" parent="shoulder" child="upper-arm">
      <dh alpha="-90"/>
      <limit lower="-135" upper="135" effort="10"/>
    </joint>
    <joint name="j3" type="revolute" parent="upper-arm" child="forearm">
      <dh a="203.2" d="60"/>
      <limit lower="-135" upper="135" effort="5"/>
    </joint>
    <joint name="j4" type="revolute" parent="forearm" child="wrist">
      <dh alpha="-90" d="203.2"/>
      <limit lower="-170" upper="170" effort="1"/>
    </joint>
    <joint name="j5" type="revolute" parent="wrist" child="wrist-bend">
      <dh alpha="90"/>
      <limit lower="-100" upper="100" effort="1"/>
    </joint>
    <joint name="j6" type="revolute" parent="wrist-bend" child="hand">
      <dh alpha="-90"/>
      <limit lower="-180" upper="180" effort="1"/>
    </joint>
  </robot>
  <obstacle name="floor">
    <box size="2000 2000 20" xyz="0 0 -10"/>
  </obstacle>
  <!-- the direct way is blocked: a wall through the robot's axis, 500 mm high, so the hand
       must climb over it (and the arm fold up under the shoulder) -->
  <obstacle name="wall">
    <box size="1400 20 500" xyz="0 0 250"/>
  </obstacle>
  <!-- and a low block on each side in front of the wall, so the hand must first rise -->
  <obstacle name="block-a">
    <box size="120 120 250" xyz="0 0 125"/>
    <pose x="230" y="-110"/>
  </obstacle>
  <obstacle name="block-b">
    <box size="120 120 250" xyz="0 0 125"/>
    <pose x="230" y="110"/>
  </obstacle>
  <task name="detour">
    <start t="0" q="-70 30 -60 0 30 0"/>
    <goal t="60" q="70 30 -60 0 30 0"/>
  </task>
</scene>
