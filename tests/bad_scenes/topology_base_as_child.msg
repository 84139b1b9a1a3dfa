topology_base_as_child.xml:13: <joint> attribute child="base": link 'base' is the base of robot 'arm' (its first link) and cannot be the child of a joint
