<?xml version="1.0" encoding="UTF-8"?>
<!--
  A conveyor cell: parts come one after another along a belt, and an arm must pass its
  gripper across the belt between them.

  The arm is SCARA-like: a column bolted to a plinth, a horizontal arm 0.8 m long at 0.9 m
  height turning about the column (joint `yaw`, about world z), and a gripper rod at the arm's
  end that a vertical joint (`lift`) raises by up to 0.3 m. Lowered, the rod reaches down to
  z = 0.45 m, below the tops of the parts (z = 0.55 m) and 0.05 m above the belt.

  The belt runs along world x at y = 0.8 m, its top at z = 0.4 m. The parts are 0.15 m cubes
  on it moving at 0.2 m/s, one every 3 s (0.6 m apart). They are written as one <stream>:
  six copies part.0 … part.5 of one obstacle, copy k following the template's formula 3·k s
  later. Each copy is an obstacle of its own that moves continuously, so σ = 0.2 m/s holds for
  every one (a single part wrapping around with mod() would jump back to the belt's start,
  which no σ bounds). Before it enters and after it leaves, clamp() holds a part at x = ∓2 m,
  out of the arm's reach (0.8 m). part.0 passes x = 0 at t = 4 s, part.1 at t = 7 s.

  Task: swing the gripper, lowered, from the right of the belt (yaw 30°) across it to the left
  (yaw 150°) between t = 0 s and t = 8 s. The straight motion crosses the belt (yaw 90°, x = 0)
  at t = 4 s and meets part.0; the planner finds a motion that crosses in a gap (before part.0,
  between part.0 and part.1, or over the parts with the lift).

  The column stands on the plinth: their faces touch, which is closer than any precision p.
  <exclude_obstacle> says they may: without it every motion of the arm would collide (`tvplan
  check` names the pair and prints this line).

  Holding at rest needs no torque at `yaw` (its axis is vertical) and the rod's weight at
  `lift`: 2700 kg/m³ · π·0.03²·0.4 m³ · 9.81 m/s² ≈ 30 N of 200 N.
-->
<scene>
  <units length="m" angle="deg"/>
  <parameters precision="0.01" step_size_revolute="10" step_size_prismatic="0.05" step_size_time="0.5"
              max_random="10" random_set="25" seed="1"/>
  <camera eye="2.5 -2 2" target="0 0.4 0.5" up="0 0 1" fov="45"/>

  <robot name="scara">
    <link name="column">
      <cylinder radius="0.08" length="0.9" xyz="0 0 0.45"/>
    </link>
    <link name="arm">
      <box size="0.8 0.06 0.06" xyz="0.4 0 0"/>
      <inertial density="2700"/>
    </link>
    <link name="gripper">
      <cylinder radius="0.03" length="0.4" xyz="0 0 -0.25"/>
      <inertial density="2700"/>
    </link>
    <joint name="yaw" type="revolute" parent="column" child="arm">
      <origin xyz="0 0 0.9"/>
      <limit lower="-180" upper="180" effort="50" velocity="90" acceleration="180"/>
    </joint>
    <joint name="lift" type="prismatic" parent="arm" child="gripper">
      <origin xyz="0.8 0 0"/>
      <limit lower="0" upper="0.3" effort="200" velocity="0.5" acceleration="2"/>
    </joint>
    <exclude_obstacle link="column" obstacle="plinth"/>
  </robot>

  <obstacle name="plinth">
    <box size="0.4 0.4 0.05"/>
    <pose z="-0.025"/>
  </obstacle>
  <obstacle name="belt">
    <box size="4 0.3 0.05"/>
    <pose y="0.8" z="0.375"/>
  </obstacle>
  <obstacle name="part">
    <box size="0.15 0.15 0.15"/>
    <formula x="clamp(-0.8 + 0.2*t, -2, 2)" y="0.8" z="0.475">
      <max_speed translational="0.2" rotational="0"/>
    </formula>
    <stream count="6" interval="3"/>
  </obstacle>

  <task name="cross_the_belt" robot="scara">
    <start t="0" q="30 0"/>
    <goal t="8" q="150 0"/>
  </task>
</scene>
