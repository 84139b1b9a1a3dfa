follows_unknown_joint.xml:12: <follows> attribute joint="wrist": robot 'arm' has no joint of that name
