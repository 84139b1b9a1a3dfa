<?xml version="1.0" encoding="UTF-8"?>
<!--
  Issue 17, item 6: the sliding door with a free goal time. The goal may be reached at any time
  from t = 39 s on (<goal t_min="39">, no t_max: the earliest arrival the planner can prove), and
  every joint gets the limits 30 deg/s and 60 deg/s² (the thesis gives none), which give the
  lower bound the summary's `arrival` compares with. With t="free" (no t_min) the search finds
  an arrival at about 33 s in about 3 minutes (tools/bench-time); t_min keeps this example
  quick enough for the test that plans every shipped scene.
  The original scene's description follows.

  Dissertation section 9.2.5 (lines 7826-7968, dimensions 7880-7920; Figures 9.15-9.17):
  Baginski's (1999) sliding-door benchmark made time-varying. A slender planar 6-dof arm in a
  small room, seen from above, reaches through the gap left of a sliding door and must get
  into the gap right of it; a smaller bar in front of the base moves towards the door and back.

  Given by the text: room inner bounds 1980 x 1980 mm (outer 2000 mm); six identical links,
  each 20 x 350 x 20 mm, density 0.001 g/mm3 (140 g, centre of gravity in the middle,
  Izz = 1 433 833 g mm2); joint limits -180..180 deg (self-collision matters); maximal torque
  0.07 N m; the door (upper, larger bar) moves sideways by 250.0 sin(pi/40 t) mm (period 80 s),
  the lower, smaller bar towards the door and back by -200.0 sin(pi/20 t) mm (period 40 s);
  the scene is mirror-symmetric; start (13, 73, -65, 11, -30, 30) deg base to top, goal
  mirrored, duration 40 s; precision 10, step 50, epsilon 1e-8, bang-bang path, bottom-up.
  Figure 9.16 also shows 190, 1100, 600, 120, 310 and 350 mm, read here as follows.

  Not given (the figure is not in the text), chosen here:
  - Door 1100 mm long: centred, it leaves gaps of (1980 - 1100) / 2 = 440 mm, and at its
    250 mm excursion 190 mm, the figure's 190. Lower bar 600 mm long. Both bars 120 mm thick.
  - Joints 310 mm apart: the 350 mm link overlaps its neighbours by 20 mm at each joint (a
    joint housing), so the stretched arm (6 x 310 + 20 mm) fits into the 1980 mm room, as the
    figure showing the robot in zero position requires. Zero position points at the door.
  - The base (joint 1) is on the mirror axis, 60 mm in front of the bottom wall. The door's
    centre line is 1400 mm and the lower bar's rest line 620 mm from the base (the start
    configuration's tip reaches 1466 mm, into the left gap; the lower bar clears the start
    and goal configurations at every phase). Walls 10 mm thick; every obstacle is 200 mm
    high, centred on the arm's plane (heights "are not important", the text says).
  - Positive x is to the right seen from above; the lower bar first moves towards the base.
  The straight trajectory hits the lower bar (and the door); a collision-free trajectory
  (hold until t = 20 s, fold below the lower bar while it is up, unfold into the right gap)
  is checked in tests/thesis_scenes_test.cpp.
-->
<scene>
  <units length="mm" angle="deg"/>
  <gravity xyz="0 0 -9810"/>
  <parameters trajectory_type="bang_bang_path" precision="10" step_size_revolute="50" epsilon="1e-8"
              search="bottom_up" max_random="0"/>
  <robot name="slender6">
    <link name="base">
      <cylinder radius="15" length="20"/>
    </link>
    <link name="link1"><box size="20 350 20" xyz="0 155 0"/><inertial density="1000"/></link>
    <link name="link2"><box size="20 350 20" xyz="0 155 0"/><inertial density="1000"/></link>
    <link name="link3"><box size="20 350 20" xyz="0 155 0"/><inertial density="1000"/></link>
    <link name="link4"><box size="20 350 20" xyz="0 155 0"/><inertial density="1000"/></link>
    <link name="link5"><box size="20 350 20" xyz="0 155 0"/><inertial density="1000"/></link>
    <link name="link6"><box size="20 350 20" xyz="0 155 0"/><inertial density="1000"/></link>
    <joint name="j1" type="revolute" parent="base" child="link1">
      <limit lower="-180" upper="180" effort="0.07" velocity="30" acceleration="60"/>
    </joint>
    <joint name="j2" type="revolute" parent="link1" child="link2">
      <origin xyz="0 310 0"/><limit lower="-180" upper="180" effort="0.07" velocity="30" acceleration="60"/>
    </joint>
    <joint name="j3" type="revolute" parent="link2" child="link3">
      <origin xyz="0 310 0"/><limit lower="-180" upper="180" effort="0.07" velocity="30" acceleration="60"/>
    </joint>
    <joint name="j4" type="revolute" parent="link3" child="link4">
      <origin xyz="0 310 0"/><limit lower="-180" upper="180" effort="0.07" velocity="30" acceleration="60"/>
    </joint>
    <joint name="j5" type="revolute" parent="link4" child="link5">
      <origin xyz="0 310 0"/><limit lower="-180" upper="180" effort="0.07" velocity="30" acceleration="60"/>
    </joint>
    <joint name="j6" type="revolute" parent="link5" child="link6">
      <origin xyz="0 310 0"/><limit lower="-180" upper="180" effort="0.07" velocity="30" acceleration="60"/>
    </joint>
  </robot>
  <obstacle name="room">
    <box size="2000 10 200" xyz="0 1925 0"/>
    <box size="2000 10 200" xyz="0 -65 0"/>
    <box size="10 1980 200" xyz="995 930 0"/>
    <box size="10 1980 200" xyz="-995 930 0"/>
  </obstacle>
  <obstacle name="door">
    <box size="1100 120 200"/>
    <!-- 250 mm * pi/40 1/s = 19.635 mm/s at most -->
    <formula x="250*sin(pi/40*t)" y="1400">
      <max_speed translational="19.64" rotational="0"/>
    </formula>
  </obstacle>
  <obstacle name="lower-bar">
    <box size="600 120 200"/>
    <!-- 200 mm * pi/20 1/s = 31.416 mm/s at most -->
    <formula y="620-200*sin(pi/20*t)">
      <max_speed translational="31.42" rotational="0"/>
    </formula>
  </obstacle>
  <task name="free-time">
    <start t="0" q="13 73 -65 11 -30 30"/>
    <goal t_min="39" q="-13 -73 65 -11 30 -30"/>
  </task>
</scene>
