task_unknown_robot.xml:14: <task> attribute robot="hand": the scene has no robot of that name
