<?xml version="1.0" encoding="UTF-8"?>
<!--
  Dissertation section 9.2.4 (lines 7786-7825; Figures 9.12-9.14): a Staeubli RX90 with a hand
  so heavy that joints 2 and 3 cannot hold some configurations against gravity. The robot
  lifts its hand from the ground to the top. The straight trajectory is collision-free but
  passes the forearm through the horizontal with the arm leaning forward, which joint 2
  cannot hold: only the torque limit makes it unfree. A solution keeps the hand over the
  robot's centre of mass (the upper arm leans back while the forearm swings up), "like an
  athlete lifting a heavy dumb-bell".

  Given by the text: an RX90 geometry; masses set so that the hand is very heavy; the task
  from the hand at the bottom to the top; solved for steps 1, 5, 10, 20, 50 and precisions
  1, 5, 10, 20, 50 (3 s bang-bang, 2.16 s cubic point-to-point).

  Not given, chosen here:
  - Kinematics (approximate public RX90 figures): shoulder 420 mm above the floor, upper arm
    450 mm, forearm (elbow to wrist centre) 450 mm, flange 85 mm beyond the wrist centre, no
    shoulder offset; modified DH with offsets so that q = 0 is the arm straight up, as on the
    RX90; positive j2 and j3 lean the arm forward. Joint limits of the RX90: j1 +-160,
    j2 +-137.5, j3 +-142.5, j4 +-270, j5 -105..120, j6 +-270 deg.
  - Geometry: boxes and cylinders around the links; the hand a 150 mm block on the flange.
    The floor has a 400 x 400 mm opening around the pedestal so that the static pedestal does
    not touch it.
  - Masses (explicit, boxes' inertia): shoulder 15, upper arm 20, forearm 12, wrist 2 + 1 kg,
    hand 15 kg (centre 160 mm beyond the wrist centre). Torque limits: j1 300, j2 130, j3 150,
    j4 50, j5 50, j6 20 N m. Holding the start needs 110 N m at j2, the goal none; the
    straight trajectory needs up to 1.37 times j2's limit (171 N m) just to hold the arm.
  - Task: start (0, 30, 140, 0, 0, 0) deg, the hand 135 mm above the floor in front of the
    robot; goal q = 0 (the hand at the top); duration 20 s.
  A trajectory that is collision-free and whose gravity torques stay within 90 % of the
  limits is checked in tests/thesis_scenes_test.cpp.
-->
<scene>
  <units length="mm" angle="deg"/>
  <gravity xyz="0 0 -9810"/>
  <parameters trajectory_type="bang_bang_path" precision="10" step_size_revolute="10" epsilon="1e-3"
              search="bottom_up" max_random="0"/>
  <robot name="rx90">
    <origin xyz="0 0 420"/>
    <link name="pedestal">
      <cylinder radius="130" length="300" xyz="0 0 -270"/>
    </link>
    <link name="shoulder">
      <cylinder radius="110" length="200"/>
      <inertial mass="15" com="0 0 0" inertia="0.1105 0 0 0.1105 0 0.121"/>
    </link>
    <link name="upper-arm">
      <box size="520 140 120" xyz="225 0 0"/>
      <inertial mass="20" com="225 0 0" inertia="0.05667 0 0 0.5467 0 0.5553"/>
    </link>
    <link name="forearm">
      <box size="110 400 110" xyz="0 170 0"/>
      <inertial mass="12" com="0 200 0" inertia="0.1721 0 0 0.0242 0 0.1721"/>
    </link>
    <link name="wrist">
      <cylinder radius="50" length="80" xyz="0 0 -50"/>
      <inertial mass="2" com="0 0 -50" inertia="0.002733 0 0 0.002733 0 0.003333"/>
    </link>
    <link name="wrist-bend">
      <sphere radius="45"/>
      <inertial mass="1" com="0 0 0" inertia="0.00135 0 0 0.00135 0 0.00135"/>
    </link>
    <link name="hand">
      <cylinder radius="40" length="40" xyz="0 0 65"/>
      <box size="150 150 150" xyz="0 0 160"/>
      <inertial mass="15" com="0 0 160" inertia="0.05625 0 0 0.05625 0 0.05625"/>
    </link>
    <joint name="j1" type="revolute" parent="pedestal" child="shoulder">
      <limit lower="-160" upper="160" effort="300"/>
    </joint>
    <joint name="j2" type="revolute" parent="shoulder" child="upper-arm">
      <dh alpha="-90" theta="-90"/>
      <limit lower="-137.5" upper="137.5" effort="130"/>
    </joint>
    <joint name="j3" type="revolute" parent="upper-arm" child="forearm">
      <dh a="450" theta="-90"/>
      <limit lower="-142.5" upper="142.5" effort="150"/>
    </joint>
    <joint name="j4" type="revolute" parent="forearm" child="wrist">
      <dh alpha="-90" d="450"/>
      <limit lower="-270" upper="270" effort="50"/>
    </joint>
    <joint name="j5" type="revolute" parent="wrist" child="wrist-bend">
      <dh alpha="90"/>
      <limit lower="-105" upper="120" effort="50"/>
    </joint>
    <joint name="j6" type="revolute" parent="wrist-bend" child="hand">
      <dh alpha="-90"/>
      <limit lower="-270" upper="270" effort="20"/>
    </joint>
  </robot>
  <obstacle name="floor">
    <box size="3000 1300 20" xyz="0 850 -10"/>
    <box size="3000 1300 20" xyz="0 -850 -10"/>
    <box size="1300 400 20" xyz="850 0 -10"/>
    <box size="1300 400 20" xyz="-850 0 -10"/>
  </obstacle>
  <task name="lift">
    <start t="0" q="0 30 140 0 0 0"/>
    <goal t="20" q="0 0 0 0 0 0"/>
  </task>
</scene>
