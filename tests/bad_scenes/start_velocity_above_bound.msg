start_velocity_above_bound.xml:27: <start> attribute velocity="1.5 0": task 'cross' gives dimension 'x' the speed 1.5 m/s, above its limit 1 m/s
