wrong_configuration_size.xml:16: <goal> attribute q="1 2": robot 'arm' has 1 configuration dimension, found 2 values
