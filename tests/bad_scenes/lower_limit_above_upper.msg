lower_limit_above_upper.xml:11: <limit> attribute lower="3": above upper="-3"
