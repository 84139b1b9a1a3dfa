<?xml version="1.0" encoding="UTF-8"?>
<!--
  Dissertation section 9.2.6 (lines 7969-8013; Figures 9.18-9.20): the DLR space robot with a
  26-dimensional configuration space in a field of 17 moving asteroids; it must grasp a white
  ball at a given time.

  Given by the text: joints 1-3 prismatic along x, y, z; then 7 revolute joints (the arm);
  a hand of four fingers with four revolute joints each, two at the finger's base (sideways
  and bending), two more bending; 26 joints in all; seventeen small asteroids on various
  trajectories, "quite fast"; the goal is very close to the ball to be grasped. Solved in
  30 min with precision 10, step 20, epsilon 0.001. Random tasks: start at t = 0, goal 60 s.

  Not given, chosen here:
  - Units mm and deg; no gravity (space), so no joint carries a load at rest.
  - The prismatic joints: a gantry (a fixed rail below the robot) moving the 240 x 240 x 300 mm
    torso by -500..500 mm in x and y and -300..300 mm in z; the carriages have no geometry.
  - The arm: a 7-joint light-weight arm (modified DH, alpha 0, -90, 90, 90, -90, -90, 90 deg;
    upper arm 400 mm, forearm 390 mm), cylinders r 50 and 45 mm, spheres at the joints.
  - The hand: a 110 x 110 x 50 mm palm; four fingers at the corners of a 40 mm circle, each
    with phalanges 45, 32 and 26 mm long (r 11, 10, 9 mm); spread -20..20 deg, bending
    -90 (closing)..20 deg. The palm is not tested against the proximal phalanges it carries.
  - Masses from density 500 (torso) and 1000 kg/m3; torque limits 100 N m (shoulder) down to
    0.5 N m (finger tips), forces 200 N.
  - The ball: r 20 mm, static, where the hand is at the goal (fingers caging it with 11 mm
    clearance). The goal time is 60 s (as in the random tasks).
  - The asteroids (generated with a fixed seed): eight spheres (r 45-75 mm) swing 840 mm
    sideways with period 45 s, through the space between the robot and the ball at t = 30 s
    and out of it from about 45 s on; nine tumbling boxes farther out swing on other lines
    with periods 25-70 s. All move by formulas with a declared sigma.
  - Task: start at t = 0 with the arm folded up over the torso and the hand open; goal at
    t = 60 s with the torso moved by (300, 100, -100) mm and the hand around the ball.
  The straight trajectory runs into an asteroid; a collision-free trajectory (wait until the
  swing has passed, then reach) is checked in tests/thesis_scenes_test.cpp.
-->
<scene>
  <units length="mm" angle="deg"/>
  <gravity xyz="0 0 0"/>
  <parameters trajectory_type="bang_bang_path" precision="10" step_size_revolute="20" step_size_prismatic="20"
              epsilon="0.001" search="bottom_up" max_random="0"/>
  <robot name="dlr26">
    <link name="rail"><box size="1200 60 60" xyz="0 0 -400"/></link>
    <link name="carriage-x"/>
    <link name="carriage-y"/>
    <link name="torso">
      <box size="240 240 300" xyz="0 0 150"/>
      <inertial density="500"/>
    </link>
    <link name="a1"><sphere radius="80" xyz="0 0 0"/><inertial density="1000"/></link>
    <link name="a2"><cylinder radius="50" length="280" xyz="0 -200 0" rpy="90 0 0"/><inertial density="1000"/></link>
    <link name="a3"><sphere radius="65"/><inertial density="1000"/></link>
    <link name="a4"><cylinder radius="45" length="270" xyz="0 195 0" rpy="90 0 0"/><inertial density="1000"/></link>
    <link name="a5"><sphere radius="50"/><inertial density="1000"/></link>
    <link name="a6"><cylinder radius="40" length="60" xyz="0 0 0"/><inertial density="1000"/></link>
    <link name="palm"><box size="110 110 50" xyz="0 0 95"/><inertial density="1000"/></link>
    <link name="f1-base"/>
    <link name="f1-proximal"><cylinder radius="11" length="40" xyz="25 0 0" rpy="0 90 0"/><inertial density="1000"/></link>
    <link name="f1-middle"><cylinder radius="10" length="28" xyz="17 0 0" rpy="0 90 0"/><inertial density="1000"/></link>
    <link name="f1-distal"><cylinder radius="9" length="24" xyz="14 0 0" rpy="0 90 0"/><inertial density="1000"/></link>
    <link name="f2-base"/>
    <link name="f2-proximal"><cylinder radius="11" length="40" xyz="25 0 0" rpy="0 90 0"/><inertial density="1000"/></link>
    <link name="f2-middle"><cylinder radius="10" length="28" xyz="17 0 0" rpy="0 90 0"/><inertial density="1000"/></link>
    <link name="f2-distal"><cylinder radius="9" length="24" xyz="14 0 0" rpy="0 90 0"/><inertial density="1000"/></link>
    <link name="f3-base"/>
    <link name="f3-proximal"><cylinder radius="11" length="40" xyz="25 0 0" rpy="0 90 0"/><inertial density="1000"/></link>
    <link name="f3-middle"><cylinder radius="10" length="28" xyz="17 0 0" rpy="0 90 0"/><inertial density="1000"/></link>
    <link name="f3-distal"><cylinder radius="9" length="24" xyz="14 0 0" rpy="0 90 0"/><inertial density="1000"/></link>
    <link name="f4-base"/>
    <link name="f4-proximal"><cylinder radius="11" length="40" xyz="25 0 0" rpy="0 90 0"/><inertial density="1000"/></link>
    <link name="f4-middle"><cylinder radius="10" length="28" xyz="17 0 0" rpy="0 90 0"/><inertial density="1000"/></link>
    <link name="f4-distal"><cylinder radius="9" length="24" xyz="14 0 0" rpy="0 90 0"/><inertial density="1000"/></link>
    <joint name="px" type="prismatic" parent="rail" child="carriage-x">
      <origin rpy="0 90 0"/>
      <limit lower="-500" upper="500" effort="200"/>
    </joint>
    <joint name="py" type="prismatic" parent="carriage-x" child="carriage-y">
      <origin rpy="-90 0 0"/>
      <limit lower="-500" upper="500" effort="200"/>
    </joint>
    <joint name="pz" type="prismatic" parent="carriage-y" child="torso">
      <origin rpy="0 -90 0"/>
      <limit lower="-300" upper="300" effort="200"/>
    </joint>
    <joint name="a1" type="revolute" parent="torso" child="a1">
      <origin xyz="0 0 380"/>
      <limit lower="-170" upper="170" effort="100"/>
    </joint>
    <joint name="a2" type="revolute" parent="a1" child="a2">
      <dh alpha="-90"/>
      <limit lower="-120" upper="120" effort="100"/>
    </joint>
    <joint name="a3" type="revolute" parent="a2" child="a3">
      <dh alpha="90" d="400"/>
      <limit lower="-170" upper="170" effort="50"/>
    </joint>
    <joint name="a4" type="revolute" parent="a3" child="a4">
      <dh alpha="90"/>
      <limit lower="-120" upper="120" effort="50"/>
    </joint>
    <joint name="a5" type="revolute" parent="a4" child="a5">
      <dh alpha="-90" d="390"/>
      <limit lower="-170" upper="170" effort="20"/>
    </joint>
    <joint name="a6" type="revolute" parent="a5" child="a6">
      <dh alpha="-90"/>
      <limit lower="-120" upper="120" effort="20"/>
    </joint>
    <joint name="a7" type="revolute" parent="a6" child="palm">
      <dh alpha="90"/>
      <limit lower="-170" upper="170" effort="10"/>
    </joint>
    <joint name="f1-spread" type="revolute" parent="palm" child="f1-base">
      <origin xyz="28.2843 28.2843 120" rpy="0 -90 -135"/>
      <limit lower="-20" upper="20" effort="1"/>
    </joint>
    <joint name="f1-bend1" type="revolute" parent="f1-base" child="f1-proximal">
      <origin rpy="90 0 0"/>
      <limit lower="-90" upper="20" effort="1"/>
    </joint>
    <joint name="f1-bend2" type="revolute" parent="f1-proximal" child="f1-middle">
      <origin xyz="45 0 0"/>
      <limit lower="-90" upper="10" effort="0.5"/>
    </joint>
    <joint name="f1-bend3" type="revolute" parent="f1-middle" child="f1-distal">
      <origin xyz="32 0 0"/>
      <limit lower="-90" upper="10" effort="0.5"/>
    </joint>
    <joint name="f2-spread" type="revolute" parent="palm" child="f2-base">
      <origin xyz="-28.2843 28.2843 120" rpy="0 -90 -45"/>
      <limit lower="-20" upper="20" effort="1"/>
    </joint>
    <joint name="f2-bend1" type="revolute" parent="f2-base" child="f2-proximal">
      <origin rpy="90 0 0"/>
      <limit lower="-90" upper="20" effort="1"/>
    </joint>
    <joint name="f2-bend2" type="revolute" parent="f2-proximal" child="f2-middle">
      <origin xyz="45 0 0"/>
      <limit lower="-90" upper="10" effort="0.5"/>
    </joint>
    <joint name="f2-bend3" type="revolute" parent="f2-middle" child="f2-distal">
      <origin xyz="32 0 0"/>
      <limit lower="-90" upper="10" effort="0.5"/>
    </joint>
    <joint name="f3-spread" type="revolute" parent="palm" child="f3-base">
      <origin xyz="-28.2843 -28.2843 120" rpy="0 -90 45"/>
      <limit lower="-20" upper="20" effort="1"/>
    </joint>
    <joint name="f3-bend1" type="revolute" parent="f3-base" child="f3-proximal">
      <origin rpy="90 0 0"/>
      <limit lower="-90" upper="20" effort="1"/>
    </joint>
    <joint name="f3-bend2" type="revolute" parent="f3-proximal" child="f3-middle">
      <origin xyz="45 0 0"/>
      <limit lower="-90" upper="10" effort="0.5"/>
    </joint>
    <joint name="f3-bend3" type="revolute" parent="f3-middle" child="f3-distal">
      <origin xyz="32 0 0"/>
      <limit lower="-90" upper="10" effort="0.5"/>
    </joint>
    <joint name="f4-spread" type="revolute" parent="palm" child="f4-base">
      <origin xyz="28.2843 -28.2843 120" rpy="0 -90 135"/>
      <limit lower="-20" upper="20" effort="1"/>
    </joint>
    <joint name="f4-bend1" type="revolute" parent="f4-base" child="f4-proximal">
      <origin rpy="90 0 0"/>
      <limit lower="-90" upper="20" effort="1"/>
    </joint>
    <joint name="f4-bend2" type="revolute" parent="f4-proximal" child="f4-middle">
      <origin xyz="45 0 0"/>
      <limit lower="-90" upper="10" effort="0.5"/>
    </joint>
    <joint name="f4-bend3" type="revolute" parent="f4-middle" child="f4-distal">
      <origin xyz="32 0 0"/>
      <limit lower="-90" upper="10" effort="0.5"/>
    </joint>
    <self_collision>
      <exclude link1="palm" link2="f1-proximal"/>
      <exclude link1="palm" link2="f2-proximal"/>
      <exclude link1="palm" link2="f3-proximal"/>
      <exclude link1="palm" link2="f4-proximal"/>
    </self_collision>
  </robot>
  <obstacle name="white-ball">
    <sphere radius="20"/>
    <pose x="1154.6" y="100" z="166.1"/>
  </obstacle>
  <obstacle name="asteroid-1">
    <sphere radius="65"/>
    <formula x="536.94-13.06*sin(0.139626*t-5.759587)" y="473.82+413.82*sin(0.139626*t-5.759587)" z="870.6+70.6*sin(0.139626*t-5.759587)">
      <max_speed translational="58.71" rotational="0.0"/>
    </formula>
  </obstacle>
  <obstacle name="asteroid-2">
    <sphere radius="45"/>
    <formula x="704.46+4.46*sin(0.139626*t-5.759587)" y="-264.51-414.51*sin(0.139626*t-5.759587)" z="582.48-67.52*sin(0.139626*t-5.759587)">
      <max_speed translational="58.71" rotational="0.0"/>
    </formula>
  </obstacle>
  <obstacle name="asteroid-3">
    <sphere radius="65"/>
    <formula x="901.21+51.21*sin(0.139626*t-5.759587)" y="456.66+416.66*sin(0.139626*t-5.759587)" z="513.14+13.14*sin(0.139626*t-5.759587)">
      <max_speed translational="58.71" rotational="0.0"/>
    </formula>
  </obstacle>
  <obstacle name="asteroid-4">
    <sphere radius="55"/>
    <formula x="591.77-8.23*sin(0.139626*t-5.759587)" y="-213.55-413.55*sin(0.139626*t-5.759587)" z="347.14-72.86*sin(0.139626*t-5.759587)">
      <max_speed translational="58.71" rotational="0.0"/>
    </formula>
  </obstacle>
  <obstacle name="asteroid-5">
    <sphere radius="45"/>
    <formula x="786.4+6.4*sin(0.139626*t-5.759587)" y="397.92+417.92*sin(0.139626*t-5.759587)" z="258.71-41.29*sin(0.139626*t-5.759587)">
      <max_speed translational="58.71" rotational="0.0"/>
    </formula>
  </obstacle>
  <obstacle name="asteroid-6">
    <sphere radius="45"/>
    <formula x="873.25-46.75*sin(0.139626*t-5.759587)" y="-234.19-414.19*sin(0.139626*t-5.759587)" z="831.57+51.57*sin(0.139626*t-5.759587)">
      <max_speed translational="58.71" rotational="0.0"/>
    </formula>
  </obstacle>
  <obstacle name="asteroid-7">
    <sphere radius="55"/>
    <formula x="510.44+10.44*sin(0.139626*t-5.759587)" y="519.35+419.35*sin(0.139626*t-5.759587)" z="620.87+20.87*sin(0.139626*t-5.759587)">
      <max_speed translational="58.71" rotational="0.0"/>
    </formula>
  </obstacle>
  <obstacle name="asteroid-8">
    <sphere radius="45"/>
    <formula x="866.99-13.01*sin(0.139626*t-5.759587)" y="-299.62-419.62*sin(0.139626*t-5.759587)" z="232.33+12.33*sin(0.139626*t-5.759587)">
      <max_speed translational="58.71" rotational="0.0"/>
    </formula>
  </obstacle>
  <obstacle name="asteroid-9">
    <box size="100 70 60"/>
    <formula x="1375.62+123.81*sin(0.207361*t+1.938248)" y="645.24-125.05*sin(0.207361*t+1.938248)" z="-7.66+31.96*sin(0.207361*t+1.938248)" yaw="14.58*t" roll="7.29*t">
      <max_speed translational="37.13" rotational="16.33"/>
    </formula>
  </obstacle>
  <obstacle name="asteroid-10">
    <box size="120 84 72"/>
    <formula x="1403.59+149.63*sin(0.132728*t+3.340897)" y="381.8-18.57*sin(0.132728*t+3.340897)" z="459.43+228.55*sin(0.132728*t+3.340897)" yaw="10.42*t" roll="5.21*t">
      <max_speed translational="36.38" rotational="11.67"/>
    </formula>
  </obstacle>
  <obstacle name="asteroid-11">
    <box size="100 70 60"/>
    <formula x="1786.91+106.09*sin(0.129194*t+5.498651)" y="358.19-98.05*sin(0.129194*t+5.498651)" z="-85.04+222.02*sin(0.129194*t+5.498651)" yaw="6.77*t" roll="3.39*t">
      <max_speed translational="34.26" rotational="7.58"/>
    </formula>
  </obstacle>
  <obstacle name="asteroid-12">
    <box size="140 98 84"/>
    <formula x="1440.73+31.36*sin(0.092006*t+0.487704)" y="-284.3+156.12*sin(0.092006*t+0.487704)" z="1086.56+171.92*sin(0.092006*t+0.487704)" yaw="10.1*t" roll="5.05*t">
      <max_speed translational="21.59" rotational="11.31"/>
    </formula>
  </obstacle>
  <obstacle name="asteroid-13">
    <box size="120 84 72"/>
    <formula x="1676.9+102.26*sin(0.09307*t+2.978848)" y="143.81-273.69*sin(0.09307*t+2.978848)" z="275.55+125.52*sin(0.09307*t+2.978848)" yaw="14.71*t" roll="7.35*t">
      <max_speed translational="29.63" rotational="16.46"/>
    </formula>
  </obstacle>
  <obstacle name="asteroid-14">
    <box size="140 98 84"/>
    <formula x="1506.53-92.05*sin(0.137259*t+1.055879)" y="-205.58-106.03*sin(0.137259*t+1.055879)" z="636.71+64.48*sin(0.137259*t+1.055879)" yaw="6.94*t" roll="3.47*t">
      <max_speed translational="21.23" rotational="7.77"/>
    </formula>
  </obstacle>
  <obstacle name="asteroid-15">
    <box size="100 70 60"/>
    <formula x="1568.84-178.37*sin(0.14587*t+1.745715)" y="750.27-34.13*sin(0.14587*t+1.745715)" z="344.06+24.67*sin(0.14587*t+1.745715)" yaw="15.6*t" roll="7.8*t">
      <max_speed translational="26.77" rotational="17.46"/>
    </formula>
  </obstacle>
  <obstacle name="asteroid-16">
    <box size="120 84 72"/>
    <formula x="1725.5-121.37*sin(0.197532*t+4.137582)" y="-215.21+82.35*sin(0.197532*t+4.137582)" z="-107.72-79.01*sin(0.197532*t+4.137582)" yaw="9.23*t" roll="4.61*t">
      <max_speed translational="32.95" rotational="10.33"/>
    </formula>
  </obstacle>
  <obstacle name="asteroid-17">
    <box size="100 70 60"/>
    <formula x="1580.42+81.12*sin(0.112055*t+3.238928)" y="-235.34+121.55*sin(0.112055*t+3.238928)" z="462.78-307.68*sin(0.112055*t+3.238928)" yaw="18.49*t" roll="9.25*t">
      <max_speed translational="38.21" rotational="20.7"/>
    </formula>
  </obstacle>
  <task name="grasp">
    <start t="0" q="0 0 0  -90 -30 0 -95 0 -50 0  0 0 0 0  0 0 0 0  0 0 0 0  0 0 0 0"/>
    <goal t="60" q="300 100 -100  -90 70 0 -60 0 -40 0  0 20 -40 -25  0 20 -40 -25  0 20 -40 -25  0 20 -40 -25"/>
  </task>
</scene>
