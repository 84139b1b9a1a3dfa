formula_exceeds_max_speed.xml:17: <max_speed> attribute translational="0.25": the formula moves faster, up to 0.3 m/s over the tasks' time span [0, 5] s
