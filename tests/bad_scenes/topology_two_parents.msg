topology_two_parents.xml:13: <joint> attribute child="upper": link 'upper' already is the child of joint 'shoulder' (line 10); a link has one parent
