differential_drive_negative_wheel_speed.xml:30: <wheels> attribute max_speed="-1": must be positive
