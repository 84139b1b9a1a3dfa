differential_drive_without_wheels.xml:28: <planar_base>: a differential drive without wheels: add <wheels separation=".." max_speed=".." max_acceleration=".."/>
