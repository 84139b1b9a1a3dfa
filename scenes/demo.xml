<?xml version="1.0" encoding="UTF-8"?>
<!--
  tvplan demo: a planar two-link arm and a spinning box that sweeps through its workspace.

  Written in millimetres and degrees, as the dissertation's scenes were; tvplan converts all
  of it to metres and radians when it reads the file.

  The arm stands at the world origin. Its base frame is rolled by 90°, so both joint axes
  (the local z axes) point along world -y and the arm moves in the vertical x-z plane:
  a shoulder angle of 0° points the upper arm along +x, 90° straight up. The upper arm is
  500 mm long, the forearm 400 mm, so the arm reaches 900 mm.

  Task: swing from the right (shoulder 30°) over the top to the left (shoulder 150°),
  forearm straight, between t = 0 s and t = 10 s. In both rest configurations no point of
  the arm is higher than 900·sin 30° + 30 = 480 mm.

  The obstacle, a 200 mm cube spinning at 36°/s in the arm's plane, comes from the left at
  height 700 mm and moves right at 300 mm/s: x(t) = -2000 + 300·t. Its lowest corner is at
  700 - 100·√2 ≈ 559 mm, so it passes over both rest configurations without touching them.

  - The straight motion (shoulder 30° + 12°/s · t) meets the cube: near t ≈ 6 s the arm is
    about 12° past vertical and the cube crosses the upper half of the arm's sweep.
  - A collision-free motion clearly exists: swing over the top early, before t ≈ 3 s, when
    the cube is still more than 1.1 m left of the base and out of reach (the arm's tip reaches
    x = -779 mm at the goal), then wait at the goal while the cube passes overhead. Waiting
    first and swinging after the cube has gone right also works if done fast, and so does
    folding the elbow to duck under it.

  Torque limits hold at rest: gravity needs at most 9.81·(2·0.25 + 2.7·0.7) = 23.4 N·m at the
  shoulder (arm horizontal, forearm of aluminium: 2700 kg/m³ · 0.4·0.05·0.05 m³ = 2.7 kg) and
  9.81·2.7·0.2 = 5.3 N·m at the elbow, against limits of 60 and 20 N·m.
-->
<scene>
  <units length="mm" angle="deg"/>
  <gravity xyz="0 0 -9810"/>
  <parameters trajectory_type="bang_bang_path" precision="10" step_size_revolute="10" step_size_time="0.5"
              time_distance="0.032" search="bottom_up" max_random="10" random_set="25" seed="1"/>
  <camera eye="0 -3000 600" target="0 0 400" up="0 0 1" fov="45"/>

  <robot name="arm">
    <origin xyz="0 0 0" rpy="90 0 0"/>
    <link name="base">
      <cylinder radius="60" length="120"/>
    </link>
    <link name="upper_arm">
      <box size="500 60 60" xyz="250 0 0"/>
      <!-- a 2 kg bar 500 × 60 × 60 mm: I = m/12 · (b² + c², a² + c², a² + b²) -->
      <inertial mass="2" com="250 0 0" inertia="0.0012 0 0 0.042267 0 0.042267"/>
    </link>
    <link name="forearm">
      <box size="400 50 50" xyz="200 0 0"/>
      <inertial density="2700"/>
      <collision_centre xyz="200 0 0"/>
    </link>
    <joint name="shoulder" type="revolute" parent="base" child="upper_arm">
      <limit lower="-10" upper="190" effort="60" velocity="120" acceleration="360"/>
    </joint>
    <joint name="elbow" type="revolute" parent="upper_arm" child="forearm">
      <origin xyz="500 0 0"/>
      <limit lower="-150" upper="150" effort="20" velocity="180" acceleration="540"/>
    </joint>
  </robot>

  <obstacle name="cube">
    <box size="200 200 200"/>
    <formula x="-2000 + 300*t" z="700" pitch="36*t">
      <max_speed translational="300" rotational="36"/>
    </formula>
  </obstacle>

  <task name="swing" robot="arm">
    <start t="0" q="30 0"/>
    <goal t="10" q="150 0"/>
  </task>
</scene>
