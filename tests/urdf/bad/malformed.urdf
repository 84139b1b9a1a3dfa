<?xml version="1.0"?>
<robot name="cut">
  <link name="base">
