<?xml version="1.0" encoding="UTF-8"?>
<!-- A KUKA KR5 sixx R650 from its URDF (Debian dart-doc, BSD-2-clause, installed by tools/setup)
     swings its first joint from -90 to +90 degrees while a box drops through the place its
     forearm passes at mid-time. The URDF's world joint turns the robot for DART's Y-up world
     (rpy -1.57 0 0, 0.5 m along -y); the <origin> turns it back to tvplan's Z-up world (90 deg
     about x leaves 0.0008 rad of the URDF's rounded 1.57) and lifts the base onto z = 0.
     The URDF gives effort="0" (unknown) for every joint: tvplan reads that as no torque limit,
     so efforts are computed and plotted but not rated. Velocities are KUKA's, from the URDF;
     accelerations are not in URDF: set here. The straight trajectory hits the box with the
     forearm at t = 2.6 s; tvplan solves it with 4 base points in 0.6 s (one thread, seed 1). -->
<scene>
  <units length="m" angle="deg"/>
  <parameters precision="0.01" step_size_revolute="10" seed="1"/>
  <robot name="kr5" urdf="/usr/share/doc/dart/data/urdf/KR5/KR5 sixx R650.urdf">
    <origin xyz="0 0 0.5" rpy="90 0 0"/>
    <!-- collision centres near the middle of the arm links (in each URDF link's frame) -->
    <link_override name="bicep" collision_centre="0 0 0.135"/>
    <link_override name="forearm" collision_centre="0.09 0 0"/>
    <joint_override name="shoulder_yaw" acceleration="180"/>
    <joint_override name="shoulder_pitch" acceleration="180"/>
    <joint_override name="elbow_pitch" acceleration="180"/>
    <joint_override name="elbow_roll" acceleration="360"/>
    <joint_override name="wrist_pitch" acceleration="360"/>
    <joint_override name="wrist_roll" acceleration="360"/>
    <!-- the palm rests 6 mm from the forearm (two joints apart) in the URDF's zero pose -->
    <disable_collisions link1="forearm" link2="palm"/>
  </robot>
  <obstacle name="falling_box">
    <box size="0.15 0.15 0.15"/>
    <formula x="0.4" y="0" z="1.3 - 0.2*t">
      <max_speed translational="0.2" rotational="0"/>
    </formula>
  </obstacle>
  <task name="swing">
    <start t="0" q="-90 0 0 0 0 0"/>
    <goal t="6" q="90 0 0 0 0 0"/>
  </task>
</scene>
