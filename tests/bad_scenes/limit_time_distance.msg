limit_time_distance.xml:4: <parameters> attribute time_distance="1e-9": must be at least 1e-06 s
