<?xml version="1.0" encoding="UTF-8"?>
<!-- Bad scene: the goal opens the jaws so far that the following jaw leaves its limits
     (the dimension's limits are the intersection of both jaws' limits, Def. 4.6). -->
<scene>
  <units length="cm" angle="deg"/>
  <robot name="gripper">
    <link name="palm"/>
    <link name="left"/>
    <link name="right"/>
    <joint name="left_jaw" type="prismatic" parent="palm" child="left">
      <limit lower="0" upper="6" effort="50"/>
    </joint>
    <joint name="right_jaw" type="prismatic" parent="palm" child="right">
      <limit lower="-4" upper="0" effort="50"/>
      <follows joint="left_jaw" factor="-1"/>
    </joint>
  </robot>
  <task name="open">
    <start t="0" q="1"/>
    <goal t="2" q="5"/>
  </task>
</scene>
