<?xml version="1.0" encoding="UTF-8"?>
<!-- Bad scene: a link–obstacle exclusion naming a link the robot does not have. -->
<scene>
  <robot name="arm">
    <link name="base">
      <box size="0.2 0.2 0.1" xyz="0 0 0.05"/>
    </link>
    <link name="upper">
      <box size="0.5 0.05 0.05" xyz="0.25 0 0"/>
      <inertial mass="1" com="0.25 0 0" inertia="0.0004 0 0 0.021 0 0.021"/>
    </link>
    <joint name="shoulder" type="revolute" parent="base" child="upper">
      <limit lower="-3" upper="3" effort="50"/>
    </joint>
    <exclude_obstacle link="bsae" obstacle="table"/>
  </robot>
  <obstacle name="table">
    <box size="1 1 0.1"/>
    <pose z="-0.05"/>
  </obstacle>
  <task name="move">
    <start t="0" q="0"/>
    <goal t="5" q="1"/>
  </task>
</scene>
