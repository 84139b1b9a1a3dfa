goal_window_empty.xml:16: <goal> attribute t_min="6": the goal window is empty: t_min is after t_max="4"
