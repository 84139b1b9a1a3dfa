limit_box_too_large.xml:8: <box> attribute size="2e300 2e300 2e300": 2e+300 m is beyond the limit of 1e+06 m for any coordinate or size
