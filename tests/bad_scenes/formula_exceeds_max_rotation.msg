formula_exceeds_max_rotation.xml:17: <max_speed> attribute rotational="1.5": the formula turns faster, up to 2 rad/s over the tasks' time span [0, 5] s
