duplicate_link_name.xml:10: <link> attribute name="upper": robot 'arm' already has a link of that name (line 6)
