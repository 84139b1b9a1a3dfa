<?xml version="1.0" encoding="UTF-8"?>
<!--
  A gripper with dependent jaws (dissertation Fig. 4.5, left; Def. 4.6), written in
  centimetres and degrees.

  The wrist turns the palm about the vertical axis. The two jaws are prismatic joints whose
  z axes both point along the palm's +y. The left jaw is independent; the right jaw follows
  it with f(x) = -1·x, so the jaws open and close symmetrically and the robot has three
  joints but only two configuration dimensions: (wrist [deg], left_jaw [cm]).
  The left jaw allows 0…6 cm and the right jaw -6…0 cm, so the jaw dimension ranges over
  0…6 cm. The palm carries two branches of the link tree, one per jaw.
-->
<scene>
  <units length="cm" angle="deg"/>
  <gravity xyz="0 0 -981"/>
  <parameters precision="0.5" step_size_revolute="10" step_size_prismatic="0.5"/>

  <robot name="gripper">
    <link name="base">
      <cylinder radius="5" length="10" xyz="0 0 5"/>
    </link>
    <link name="palm">
      <box size="4 16 3" xyz="0 0 1.5"/>
      <!-- 0.5 kg block 4 × 16 × 3 cm: I = m/12 · (b² + c², a² + c², a² + b²) [kg·m²] -->
      <inertial mass="0.5" com="0 0 1.5" inertia="0.00110417 0 0 0.00010417 0 0.00113333"/>
    </link>
    <!-- Each jaw frame is rolled by -90°: its z axis (the motion) points along the palm's +y
         and its -y axis points up, so the finger box extends upwards from the palm. -->
    <link name="left_finger">
      <box size="2 6 1" xyz="0 -3 0"/>
      <inertial density="7850"/>
    </link>
    <link name="right_finger">
      <box size="2 6 1" xyz="0 -3 0"/>
      <inertial density="7850"/>
    </link>
    <joint name="wrist" type="revolute" parent="base" child="palm">
      <origin xyz="0 0 10"/>
      <limit lower="-180" upper="180" effort="10" velocity="90"/>
    </joint>
    <joint name="left_jaw" type="prismatic" parent="palm" child="left_finger">
      <origin xyz="0 1 3.5" rpy="-90 0 0"/>
      <limit lower="0" upper="6" effort="50" velocity="10"/>
    </joint>
    <joint name="right_jaw" type="prismatic" parent="palm" child="right_finger">
      <origin xyz="0 -1 3.5" rpy="-90 0 0"/>
      <limit lower="-6" upper="0" effort="50" velocity="10"/>
      <follows joint="left_jaw" factor="-1" offset="0"/>
    </joint>
    <!-- The fingers never reach each other's side; testing them against each other is wasted. -->
    <self_collision>
      <exclude link1="left_finger" link2="right_finger"/>
    </self_collision>
  </robot>

  <!-- The table's top is 1 cm below the base, more than the precision p = 0.5 cm: a body
       exactly p away is rated as touching. -->
  <obstacle name="table">
    <box size="100 100 1"/>
    <pose z="-1.5"/>
  </obstacle>
  <obstacle name="post">
    <cylinder radius="1.5" length="30"/>
    <pose x="12" y="6" z="15"/>
  </obstacle>

  <task name="turn_and_open" robot="gripper">
    <start t="0" q="0 1"/>
    <goal t="5" q="90 5"/>
  </task>
</scene>
