limit_segments.xml:15: <sphere> attribute segments="1024": must be between 3 and 256
