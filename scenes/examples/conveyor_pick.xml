<?xml version="1.0" encoding="UTF-8"?>
<!--
  Issue 17, item 6: a pick from a moving conveyor, the goal moving along the belt.
  A gantry: a carriage runs along world x on a rail 1.2 m above the floor, 0.12 m beside the
  rod (joint `x`), and a
  gripper rod 0.6 m long hangs from it and moves up and down (joint `z`, world z; its lower end
  at z = 0.6 m + z). A belt along x carries a part (a 0.15 m cube, top at z = 0.55 m) at
  0.2 m/s: x = -0.8 + 0.2·t m. The goal is the pick pose over the part, 2 cm above its top:
  x = -0.8 + 0.2·t, z = -0.03 m, a formula of t per configuration dimension (<q_formula>), to
  be reached as early as possible between t = 1 s and t = 8 s.
  What is met at arrival: the goal's position and velocity at the arrival time (the part below
  the gripper, the carriage moving with the belt at 0.2 m/s), so a grasp can follow the part
  (schemas/FORMAT.md, Boundary velocities).
-->
<scene>
  <units length="m" angle="deg"/>
  <parameters precision="0.01" step_size_prismatic="0.05" step_size_time="0.1" max_random="2"/>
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
  <obstacle name="belt">
    <box size="4 0.3 0.05"/>
    <pose z="0.375"/>
  </obstacle>
  <obstacle name="part">
    <box size="0.15 0.15 0.15"/>
    <formula x="-0.8 + 0.2*t" z="0.475">
      <max_speed translational="0.2" rotational="0"/>
    </formula>
  </obstacle>
  <task name="pick" robot="gantry">
    <start t="0" q="0.6 0.2"/>
    <goal t_min="1" t_max="8">
      <q_formula dof="x" q="-0.8 + 0.2*t"/>
      <q_formula dof="z" q="-0.03"/>
    </goal>
  </task>
</scene>
