exclude_obstacle_unknown_link.xml:15: <exclude_obstacle> attribute link="bsae": robot 'arm' has no link of that name (links: base, upper)
