<?xml version="1.0" encoding="UTF-8"?>
<scene>
  <units length="m" angle="rad"/>
  <robot name="r">
