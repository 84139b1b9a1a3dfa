long_configuration_echo.xml:18: <goal> attribute q="0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 … 0 0 0 0 0 (3000 values)": robot 'arm' has 1 configuration dimension, found 3000 values
