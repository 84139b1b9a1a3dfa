exclude_obstacle_unknown_obstacle.xml:15: <exclude_obstacle> attribute obstacle="tabel": the scene has no obstacle of that name (obstacles: table, wall)
