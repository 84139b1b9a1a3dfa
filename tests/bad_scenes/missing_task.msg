missing_task.xml:3: <scene> needs at least one <task>
