<?xml version="1.0" encoding="UTF-8"?>
<!--
  Dissertation section 9.2.1 (lines 6761-7102, dimensions 6780-6823; Figures 9.2-9.5):
  a two-degree-of-freedom arm inside a cube that rotates about its centre at 0.1 rad/s.
  The arm must fold its elbow from one side to the other (q2 from +133 deg to -139 deg, so
  through 0: stretched out), which only fits while a corner of the cube is opposite the base.

  Given by the text: cube walls 1.5 m outside / 1.4 m inside; rotation 0.1 rad/s about the
  centre, counter-clockwise; base (axis of joint 1) 0.335 m from the centre; arms about 0.7 m
  and 0.6 m long; centre of gravity (0.3, 0, 0) m in each joint frame; 1 kg each;
  Izz = 30.867e-3 kg m2 at the centre of gravity; gravity along the links' negative z (the
  joint axes, so gravity loads no joint); joint limits -160..160 deg; maximal torque 0.1 N m;
  start (-63.61, 133.01) deg at t = 0, goal (-52.05, -138.80) deg at t = 25 s.
  Parameters: the best cell of Table 9.3 (bang-bang path, bottom-up, precision 20 mm,
  step 20, epsilon 1e-8).

  Not given, chosen here:
  - Joint 2 sits 0.575 m from joint 1 (the 0.575 m of Figure 9.2); arm 1 is a 0.7 x 0.05 x
    0.05 m box from -0.0625 m to 0.6375 m (so "about 0.7 m", centre 0.2875 m), arm 2 a
    0.6 x 0.05 x 0.05 m box from 0 to 0.6 m; arm 2 is raised 0.05 m so the arms stack.
    Reach 1.175 m: stretched out, the arm fits in the cube only towards a corner.
  - The cube is four side walls 0.05 m thick and 1.5 m high, open at top and bottom (the
    base is fixed in the world, not on the cube); at t = 0 its walls are parallel to the
    world axes; the base lies on the world's negative x axis.
  - Ixx = 4.167e-4 and Iyy = Izz kg m2 (a slender 0.05 m thick rod along x).
  The straight trajectory hits a wall at about t = 6 s; a collision-free one (the arm turns
  towards a corner that comes round at t = 14..17 s and stretches there) is checked in
  tests/thesis_scenes_test.cpp.
-->
<scene>
  <units length="m" angle="deg"/>
  <gravity xyz="0 0 -9.81"/>
  <parameters trajectory_type="bang_bang_path" precision="0.02" step_size_revolute="20" epsilon="1e-8"
              search="bottom_up" max_random="0"/>
  <robot name="arm">
    <origin xyz="-0.335 0 0"/>
    <link name="base">
      <cylinder radius="0.04" length="0.1"/>
    </link>
    <link name="arm1">
      <box size="0.7 0.05 0.05" xyz="0.2875 0 0"/>
      <inertial mass="1" com="0.3 0 0" inertia="4.167e-4 0 0 30.867e-3 0 30.867e-3"/>
    </link>
    <link name="arm2">
      <box size="0.6 0.05 0.05" xyz="0.3 0 0"/>
      <inertial mass="1" com="0.3 0 0" inertia="4.167e-4 0 0 30.867e-3 0 30.867e-3"/>
    </link>
    <joint name="j1" type="revolute" parent="base" child="arm1">
      <limit lower="-160" upper="160" effort="0.1"/>
    </joint>
    <joint name="j2" type="revolute" parent="arm1" child="arm2">
      <origin xyz="0.575 0 0.05"/>
      <limit lower="-160" upper="160" effort="0.1"/>
    </joint>
  </robot>
  <obstacle name="cube">
    <box size="1.5 0.05 1.5" xyz="0 0.725 0"/>
    <box size="1.5 0.05 1.5" xyz="0 -0.725 0"/>
    <box size="0.05 1.4 1.5" xyz="0.725 0 0"/>
    <box size="0.05 1.4 1.5" xyz="-0.725 0 0"/>
    <!-- 0.1 rad/s counter-clockwise, written in the file's degrees -->
    <formula yaw="0.1*t*180/pi">
      <max_speed translational="0" rotational="5.7296"/>
    </formula>
  </obstacle>
  <task name="figure-9.3">
    <start t="0" q="-63.61 133.01"/>
    <goal t="25" q="-52.05 -138.80"/>
  </task>
</scene>
