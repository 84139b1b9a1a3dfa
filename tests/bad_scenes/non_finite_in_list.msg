non_finite_in_list.xml:8: <inertial> attribute com="0.25 NaN 0": 'NaN' is not a finite number
