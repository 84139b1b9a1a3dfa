planar_base_negative_speed.xml:65: <planar_base> attribute max_speed="-0.8": must be positive
