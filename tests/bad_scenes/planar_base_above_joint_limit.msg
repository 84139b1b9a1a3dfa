planar_base_above_joint_limit.xml:65: <planar_base> attribute max_speed="1.5": is above the velocity limit of joint 'x', 1 m/s
