moving_goal_with_velocity.xml:16: <goal> attribute velocity="0.5": a moving goal (<q_formula>) is met with its own velocity, the formulas' derivative; give no velocity
