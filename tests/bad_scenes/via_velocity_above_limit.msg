via_velocity_above_limit.xml:16: <via> attribute velocity="1.5": task 'move' gives dimension 'shoulder' the speed 1.5 rad/s, above its limit 1 rad/s
