<?xml version="1.0" encoding="UTF-8"?>
<!--
  Two robots and two tasks in one scene, written in metres and degrees.

  "screw" is a helicoidal joint (dissertation Fig. 4.5, right): a nut turns (spin), the part
  it carries does not turn with it (counter follows spin with factor -1) and rises by
  0.1 mm per degree, 36 mm per turn (lift follows spin with factor 0.0001 m/deg). Three
  joints, one configuration dimension. The link between counter and lift has no shape and
  no mass: a link without spatial distribution (section 4.1.2).

  "slider" is a one-joint linear axis beside it. Each task is planned on its own
  (tvplan plan, option task N); the collision world of a task holds its own robot and the
  obstacles, so the two robots must not be able to meet (they stand apart). Planning them as
  a team, the robot planned first a moving obstacle for the other (seed 001), is the team
  planner's work (PlanningProblem's moving bodies are its building block).
-->
<scene>
  <units length="m" angle="deg"/>
  <parameters step_size_revolute="30" step_size_prismatic="0.02"/>

  <robot name="screw">
    <link name="frame">
      <box size="0.3 0.3 0.02" xyz="0 0 -0.01"/>
    </link>
    <link name="nut">
      <cylinder radius="0.04" length="0.03" xyz="0 0 0.015"/>
      <inertial density="7850"/>
    </link>
    <link name="derotated"/>
    <link name="carriage">
      <box size="0.2 0.05 0.02" xyz="0 0 0.04"/>
      <inertial mass="0.4" com="0 0 0.04" inertia="0.000096667 0 0 0.0013467 0 0.0014167"/>
    </link>
    <joint name="spin" type="revolute" parent="frame" child="nut">
      <limit lower="0" upper="1800" effort="5" velocity="720"/>
    </joint>
    <joint name="counter" type="revolute" parent="nut" child="derotated">
      <limit lower="-1800" upper="0" effort="5"/>
      <follows joint="spin" factor="-1"/>
    </joint>
    <joint name="lift" type="prismatic" parent="derotated" child="carriage">
      <limit lower="0" upper="0.2" effort="200" velocity="0.05"/>
      <follows joint="spin" factor="0.0001" offset="0"/>
    </joint>
    <!-- The carriage rides on the nut (they touch at the start): not a collision. -->
    <self_collision>
      <exclude link1="nut" link2="carriage"/>
    </self_collision>
  </robot>

  <robot name="slider">
    <origin xyz="0.5 0 0" rpy="0 90 0"/>
    <link name="rail">
      <box size="0.04 0.04 1" xyz="0 0 0.5"/>
    </link>
    <link name="sled">
      <box size="0.08 0.08 0.08"/>
      <inertial mass="1" inertia="0.001067 0 0 0.001067 0 0.001067"/>
    </link>
    <joint name="travel" type="prismatic" parent="rail" child="sled">
      <origin xyz="0.06 0 0"/>
      <limit lower="0" upper="1" effort="100" velocity="0.5" acceleration="2"/>
    </joint>
    <self_collision exclude_adjacent="true"/>
  </robot>

  <task name="raise" robot="screw">
    <start t="0" q="0"/>
    <goal t="8" q="1440"/>
  </task>
  <task name="traverse" robot="slider">
    <start t="0" q="0.1"/>
    <goal t="6" q="0.9"/>
  </task>
</scene>
