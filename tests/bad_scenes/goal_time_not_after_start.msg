goal_time_not_after_start.xml:16: <goal> attribute t="0": the goal time must be after the start time t="0"
