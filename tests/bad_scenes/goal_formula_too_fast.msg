goal_formula_too_fast.xml:16: the goal formula of 'shoulder' at t = 1 s moves at 1.5 rad/s, faster than the robot's velocity limit 1 rad/s: the robot could not follow it
