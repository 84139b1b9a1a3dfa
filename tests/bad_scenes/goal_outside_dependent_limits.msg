goal_outside_dependent_limits.xml:20: <goal> attribute q="5": task 'open' puts joint 'right_jaw' at -5 cm, outside its limits [-4, 0]
