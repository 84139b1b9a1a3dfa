<?xml version="1.0" encoding="UTF-8"?>
<!--
  Torque only, no obstacles: a 1-dof arm (2 kg, 1 m bar turning about a horizontal axis)
  lifts from hanging down (-90°) to straight up (+90°) in 4 s. Holding it horizontal needs
  m·g·l/2 = 9.81 N·m; the limit is 10 N·m. The straight trajectory accelerates until the
  middle and brakes after, so near the horizontal it needs about 9.81 + I·α ≈ 10.3 N·m and
  violates the limit; a trajectory that moves fast through the bottom and slowly through the
  horizontal stays within it.
-->
<scene>
  <units length="m" angle="deg"/>
  <parameters precision="0.01" step_size_revolute="10" step_size_time="0.2"/>
  <robot name="lifter">
    <origin rpy="90 0 0"/>
    <link name="base"/>
    <link name="bar">
      <box size="1 0.04 0.04" xyz="0.5 0 0"/>
      <inertial mass="2" com="0.5 0 0" inertia="0.000533 0 0 0.16693 0 0.16693"/>
    </link>
    <joint name="shoulder" type="revolute" parent="base" child="bar">
      <limit lower="-100" upper="100" effort="10" velocity="180"/>
    </joint>
  </robot>
  <task name="lift" robot="lifter">
    <start t="0" q="-90"/>
    <goal t="4" q="90"/>
  </task>
</scene>
