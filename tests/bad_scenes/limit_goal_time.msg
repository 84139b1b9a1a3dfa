limit_goal_time.xml:18: <goal> attribute t="1e9": beyond the limit of 100000 s for times and periods
