<?xml version="1.0" encoding="UTF-8"?>
<!-- Bad scene: a via to be passed faster than the joint's velocity limit of 1 rad/s (issue 17). -->
<scene>
  <robot name="arm">
    <link name="base"/>
    <link name="upper">
      <box size="0.5 0.05 0.05" xyz="0.25 0 0"/>
      <inertial mass="1" com="0.25 0 0" inertia="0.0004 0 0 0.021 0 0.021"/>
    </link>
    <joint name="shoulder" type="revolute" parent="base" child="upper">
      <limit lower="-3" upper="3" effort="50" velocity="1" acceleration="2"/>
    </joint>
  </robot>
  <task name="move">
    <start t="0" q="0"/>
    <via t="2" q="1" velocity="1.5"/>
    <goal t="5" q="2"/>
  </task>
</scene>
