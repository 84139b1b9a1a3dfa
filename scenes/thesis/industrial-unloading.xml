<?xml version="1.0" encoding="UTF-8"?>
<!--
  Dissertation section 9.2.2 (lines 7103-7240; Figures 9.6, 9.7): a 6-dof robot between two
  tables and a machine; on the machine a plate moves on a conveyor belt between the
  machine's workplace and the transport place. The robot loads the machine (a workpiece from
  table one to the transport place) and, after a little while, unloads it (from the
  transport place to table two).

  Given by the text: the links' x, y, z extents in cm in their own frames, base to top:
  L0 (20, 20, 30), L1 (16, 28, 16), L2 (32.5, 15, 31), L3 (12, 34, 12), L4 (6, 6, 26),
  L5 (6, 3, 6), L6 (24, 6, 17); a density of "4.5 g/cm2" with mass, centre of gravity and
  inertia computed from the model; maximal torques J1 0.5, J2 50, J3 50, J4 5, J5 5,
  J6 0.5 N m; loading from t = 0 to 45 s; precision 5 (start and goal are near obstacles),
  step 10, bottom-up: solved in 1.75 s with 4 base points.

  Not given, chosen here:
  - Kinematics: a Puma-like arm (modified DH) that the extents fit: shoulder 40 cm above the
    floor, upper arm a2 = 25 cm with a 16 cm elbow offset d3 (L2 is 31 cm along the
    shoulder axis), elbow part L3 34 cm and forearm roll L4 26 cm along the forearm
    (wrist centre 54 cm from the elbow), gripper L6 from 4 to 21 cm beyond the wrist
    centre (with the workpiece it carries). Each link is one box of the given extents.
  - Density: 4.5 g/cm3 (g/cm2 is an OCR or typing slip, as "g/mm2" in section 9.2.5, whose
    140 g are per volume) makes L2 alone 68 kg, which J2's 50 N m cannot lift. One tenth,
    450 kg/m3 (hollow links), is used: about 14 kg in all; holding start and goal then needs
    at most 16 N m at J2 and about 10 N m at J3.
  - Joint limits (not given): J1 -170..170, J2 and J3 -135..135, J4 -170..170,
    J5 -120..120, J6 -180..180 deg. L4-L6 are not tested against each other: they are one
    wrist, joined by the 3 cm link L5.
  - The cell: tables 40 x 40 cm, 25 cm high, left and right of the robot; the machine
    housing 50 x 80 x 100 cm in front; the conveyor belt (24 cm wide, 30 cm high) runs from
    the transport place (x = 50 cm) into the machine (workplace x = 100 cm); the plate is
    20 x 20 x 2 cm. Two guard panels 60 cm high stand between the belt and each table, so
    the straight (joint-space) move runs into a panel. The robot stands on the floor (no
    floor obstacle: nothing reaches it).
  - The plate (keyframes): at the workplace at t = 0, at the transport place from 30 to
    60 s, back in the machine from 80 to 90 s, at the transport place again from 110 s on.
  - Start and goal: the gripper pointing down, its lower end 6 cm above the table or the
    plate (5.8 cm clearance in all), so precision 5 leaves the start and goal, 10 does not.

  Task: unloading, t = 110 to 155 s (the text gives no times: the plate is back at the
  transport place at 110 s; 45 s as for loading); the straight trajectory hits guard panel two.
  A collision-free trajectory is checked in tests/thesis_scenes_test.cpp.
-->
<scene>
  <units length="cm" angle="deg"/>
  <gravity xyz="0 0 -981"/>
  <parameters trajectory_type="bang_bang_path" precision="5" step_size_revolute="10" epsilon="1e-8"
              search="bottom_up" max_random="0"/>
  <robot name="industrial6">
    <link name="L0">
      <box size="20 20 30" xyz="0 0 15"/>
    </link>
    <link name="L1">
      <box size="16 28 16"/>
      <inertial density="450"/>
    </link>
    <link name="L2">
      <box size="32.5 15 31" xyz="14.25 0 8"/>
      <inertial density="450"/>
    </link>
    <link name="L3">
      <box size="12 34 12" xyz="0 11 0"/>
      <inertial density="450"/>
    </link>
    <link name="L4">
      <box size="6 6 26" xyz="0 0 -13"/>
      <inertial density="450"/>
    </link>
    <link name="L5">
      <box size="6 3 6"/>
      <inertial density="450"/>
    </link>
    <link name="L6">
      <box size="24 6 17" xyz="0 0 12.5"/>
      <inertial density="450"/>
    </link>
    <joint name="J1" type="revolute" parent="L0" child="L1">
      <origin xyz="0 0 40"/>
      <limit lower="-170" upper="170" effort="0.5"/>
    </joint>
    <joint name="J2" type="revolute" parent="L1" child="L2">
      <dh alpha="-90"/>
      <limit lower="-135" upper="135" effort="50"/>
    </joint>
    <joint name="J3" type="revolute" parent="L2" child="L3">
      <dh a="25" d="16"/>
      <limit lower="-135" upper="135" effort="50"/>
    </joint>
    <joint name="J4" type="revolute" parent="L3" child="L4">
      <dh alpha="-90" d="54"/>
      <limit lower="-170" upper="170" effort="5"/>
    </joint>
    <joint name="J5" type="revolute" parent="L4" child="L5">
      <dh alpha="90"/>
      <limit lower="-120" upper="120" effort="5"/>
    </joint>
    <joint name="J6" type="revolute" parent="L5" child="L6">
      <dh alpha="-90"/>
      <limit lower="-180" upper="180" effort="0.5"/>
    </joint>
    <self_collision>
      <exclude link1="L4" link2="L6"/>
    </self_collision>
  </robot>
  <obstacle name="table-one">
    <box size="40 40 25" xyz="30 -55 12.5"/>
  </obstacle>
  <obstacle name="table-two">
    <box size="40 40 25" xyz="30 55 12.5"/>
  </obstacle>
  <obstacle name="machine">
    <box size="50 80 100" xyz="105 0 50"/>
  </obstacle>
  <obstacle name="conveyor">
    <box size="85 24 30" xyz="77.5 0 15"/>
  </obstacle>
  <obstacle name="fence-one">
    <box size="30 3 60" xyz="50 -22 30"/>
  </obstacle>
  <obstacle name="fence-two">
    <box size="30 3 60" xyz="50 22 30"/>
  </obstacle>
  <obstacle name="plate">
    <box size="20 20 2" xyz="0 0 31"/>
    <keyframes>
      <keyframe t="0" x="100"/>
      <keyframe t="30" x="50"/>
      <keyframe t="60" x="50"/>
      <keyframe t="80" x="100"/>
      <keyframe t="90" x="100"/>
      <keyframe t="110" x="50"/>
    </keyframes>
  </obstacle>
  <task name="unloading">
    <start t="110" q="-18.7 -104.8 20.3 0 84.5 90"/>
    <goal t="155" q="46.6 -71.7 -5.8 0 77.5 90"/>
  </task>
</scene>
