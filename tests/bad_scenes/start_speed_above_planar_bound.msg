start_speed_above_planar_bound.xml:81: <start> attribute velocity="0.6 0.6 0 0 0 0": task 'drive_past' gives the planar base the speed 0.848528 m/s, above its max_speed 0.8 m/s
