start_outside_limits.xml:15: <start> attribute q="3.5": task 'move' puts joint 'shoulder' at 3.5 rad, outside its limits [-3, 3]
