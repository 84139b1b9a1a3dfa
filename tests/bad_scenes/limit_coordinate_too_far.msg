limit_coordinate_too_far.xml:15: <pose> attribute x="2e6": 2e+06 m is beyond the limit of 1e+06 m for any coordinate or size
