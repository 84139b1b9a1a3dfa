topology_unknown_parent.xml:10: <joint> attribute parent="torso": robot 'arm' has no link of that name
