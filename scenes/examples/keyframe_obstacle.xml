<?xml version="1.0" encoding="UTF-8"?>
<!--
  A three-joint arm given by modified (Craig) Denavit-Hartenberg parameters and a ball that
  shuttles past it on periodic keyframes. Written in metres and radians.

  Joint frames follow X_PJ = Rot_x(alpha) · Trans_x(a) · Trans_z(d) · Rot_z(theta):
  the waist turns about the vertical axis 0.5 m above the base; the shoulder's axis is
  horizontal (alpha = -π/2); the elbow sits 0.4 m along the upper arm.

  The ball moves on straight lines between keyframes: from y = -0.6 m to y = 0.6 m in 4 s,
  and back in 4 s, repeating every 8 s. Its maximum speed σ is derived from the keyframes
  (1.2 m / 4 s = 0.3 m/s); keyframe obstacles do not declare it.
-->
<scene>
  <units length="m" angle="rad"/>
  <parameters trajectory_type="cubic_point_to_point" precision="0.01" step_size_revolute="0.1745"
              step_size_time="0.25" search="best"/>

  <robot name="dh_arm">
    <link name="base">
      <cylinder radius="0.1" length="0.1" xyz="0 0 0.05"/>
    </link>
    <link name="column">
      <cylinder radius="0.07" length="0.4" xyz="0 0 -0.2"/>
      <inertial density="2700"/>
    </link>
    <link name="upper_arm">
      <box size="0.4 0.08 0.08" xyz="0.2 0 0"/>
      <inertial mass="3" com="0.2 0 0" inertia="0.0032 0 0 0.0416 0 0.0416"/>
      <collision_centre xyz="0.4 0 0"/>
    </link>
    <link name="forearm">
      <box size="0.35 0.06 0.06" xyz="0.175 0 0"/>
      <sphere radius="0.05" xyz="0.35 0 0"/>
      <inertial density="2700"/>
    </link>
    <joint name="waist" type="revolute" parent="base" child="column">
      <dh a="0" alpha="0" d="0.5" theta="0"/>
      <limit lower="-2.8" upper="2.8" effort="80" velocity="2" acceleration="6"/>
    </joint>
    <joint name="shoulder" type="revolute" parent="column" child="upper_arm">
      <dh a="0" alpha="-1.5707963267948966" d="0" theta="0"/>
      <limit lower="-2.5" upper="0.5" effort="120" velocity="2" acceleration="6"/>
    </joint>
    <joint name="elbow" type="revolute" parent="upper_arm" child="forearm">
      <dh a="0.4" alpha="0" d="0" theta="0"/>
      <limit lower="-2.5" upper="2.5" effort="40" velocity="3" acceleration="9"/>
    </joint>
  </robot>

  <obstacle name="ball">
    <sphere radius="0.12" segments="24"/>
    <keyframes period="8">
      <keyframe t="0" x="0.7" y="-0.6" z="0.6"/>
      <keyframe t="4" x="0.7" y="0.6" z="0.6"/>
      <keyframe t="8" x="0.7" y="-0.6" z="0.6"/>
    </keyframes>
  </obstacle>

  <task name="reach_over" robot="dh_arm">
    <start t="0" q="-1 -0.5 0.5"/>
    <goal t="12" q="1 -0.5 0.5"/>
  </task>
</scene>
