via_outside_task_time.xml:16: <via> attribute t="7": outside the task's time: a via must lie after the start (0 s) and before the goal (5 s)
