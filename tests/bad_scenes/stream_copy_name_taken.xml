<?xml version="1.0" encoding="UTF-8"?>
<!-- Bad scene: a copy of a stream (part.1) has the name of another obstacle. -->
<scene>
  <robot name="arm">
    <link name="base">
      <box size="0.2 0.2 0.1" xyz="0 0 0.05"/>
    </link>
  </robot>
  <obstacle name="part">
    <box size="0.1 0.1 0.1"/>
    <formula x="-2 + 0.5*t" y="1">
      <max_speed translational="0.5" rotational="0"/>
    </formula>
    <stream count="3" interval="1"/>
  </obstacle>
  <obstacle name="part.1">
    <box size="0.1 0.1 0.1"/>
    <pose x="3"/>
  </obstacle>
  <task name="wait">
    <start t="0" q=""/>
    <goal t="5" q=""/>
  </task>
</scene>
