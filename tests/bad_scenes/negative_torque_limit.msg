negative_torque_limit.xml:11: <limit> attribute effort="-5": must not be negative
