<?xml version="1.0" encoding="UTF-8"?>
<!-- A Barrett WAM (7 joints) from its URDF (Debian dart-doc, BSD-2-clause, installed by
     tools/setup; its meshes named package://herb_description/…, found through <package>) turns
     its first joint by 120 degrees, elbow bent, while a ball swings through its path.
     The URDF's efforts (1.8, 1.8, 1.8, 1.6, 0.6, 0.6, 0.174 N·m) are the motors' torques before
     the cable transmissions, far below what the joints exert (holding this start pose takes
     20 N·m at /j2); the <joint_override> efforts are illustrative joint-side limits chosen for
     this scene, not Barrett's figures (the planned trajectory uses at most 17 % of /j2's, `tvplan
     verify`). Accelerations are not in URDF: set here. Solved with 4 base points in 0.7 s (one
     thread, seed 1). -->
<scene>
  <units length="m" angle="deg"/>
  <parameters precision="0.01" step_size_revolute="10" seed="1"/>
  <robot name="wam" urdf="/usr/share/doc/dart/data/urdf/wam/wam.urdf">
    <package name="herb_description" path="/usr/share/doc/dart/data/urdf/wam"/>
    <link_override name="/wam3" collision_centre="0 0 0.3"/>
    <joint_override name="/j1" effort="80" acceleration="90"/>
    <joint_override name="/j2" effort="120" acceleration="90"/>
    <joint_override name="/j3" effort="40" acceleration="180"/>
    <joint_override name="/j4" effort="40" acceleration="180"/>
    <joint_override name="/j5" effort="10" acceleration="360"/>
    <joint_override name="/j6" effort="10" acceleration="360"/>
    <joint_override name="/j7" effort="4" acceleration="360"/>
    <!-- the shoulder's three axes meet in one point, and the wrist's: the collision meshes of the
         links two apart overlap there in every pose (as an SRDF's "Never" pairs) -->
    <disable_collisions link1="/wam1" link2="/wam3" reason="Never"/>
    <disable_collisions link1="/wam4" link2="/wam6" reason="Never"/>
  </robot>
  <obstacle name="ball">
    <sphere radius="0.1"/>
    <!-- a pendulum of 1 m hung at (0.75, 0.14, 1.6): x swings ±0.5 m about 0.75 -->
    <formula x="0.75 + 0.5*sin(1.2*t)" y="0.14" z="1.6 - sqrt(1 - (0.5*sin(1.2*t))^2)">
      <max_speed translational="0.7" rotational="0"/>
    </formula>
  </obstacle>
  <task name="turn">
    <start t="0" q="-60 40 0 90 0 0 0"/>
    <goal t="6" q="60 40 0 90 0 0 0"/>
  </task>
</scene>
