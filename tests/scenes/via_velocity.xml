<?xml version="1.0" encoding="UTF-8"?>
<!--
  Issue 17: a via passed at speed. The gantry of scenes/examples/conveyor_pick.xml (carriage x
  along the rail, rod z up and down) with nothing in its way: from x = 0.6 m, z = 0.2 m at rest
  at t = 0 through x = 0 m, z = 0.1 m at t = 2 s moving at 0.3 m/s along x (a part handed over on
  the fly), to x = -0.6 m, z = 0.2 m at rest at t = 4 s.
-->
<scene>
  <units length="m" angle="deg"/>
  <gravity xyz="0 0 -9.81"/>
  <parameters precision="0.01" step_size_prismatic="0.05" step_size_time="0.1" max_random="0"/>
  <robot name="gantry">
    <origin xyz="0 0 1.2"/>
    <link name="rail">
      <box size="2.4 0.08 0.08" xyz="0 0.12 0"/>
    </link>
    <link name="carriage">
      <box size="0.1 0.1 0.1"/>
      <inertial density="2700"/>
    </link>
    <link name="gripper">
      <cylinder radius="0.02" length="0.6" xyz="0 0 -0.3"/>
      <inertial density="2700"/>
    </link>
    <joint name="x" type="prismatic" parent="rail" child="carriage">
      <origin rpy="0 90 0"/>
      <limit lower="-1" upper="1" effort="200" velocity="1" acceleration="2"/>
    </joint>
    <joint name="z" type="prismatic" parent="carriage" child="gripper">
      <origin rpy="0 -90 0"/>
      <limit lower="-0.05" upper="0.3" effort="200" velocity="0.5" acceleration="2"/>
    </joint>
  </robot>
  <task name="hand-over" robot="gantry">
    <start t="0" q="0.6 0.2"/>
    <via t="2" q="0 0.1" velocity="-0.3 0"/>
    <goal t="4" q="-0.6 0.2"/>
  </task>
</scene>
