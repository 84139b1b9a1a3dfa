differential_drive_zero_separation.xml:30: <wheels> attribute separation="0": must be positive
