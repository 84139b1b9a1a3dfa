limit_random_set.xml:4: <parameters> attribute random_set="1000000000": must be between 1 and 100000 (trajectories held at once)
