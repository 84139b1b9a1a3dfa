planar_base_unknown_drive.xml:29: <planar_base> attribute drive="ackermann": must be "holonomic" or "differential"
