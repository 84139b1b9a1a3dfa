non_finite_number.xml:11: <limit> attribute upper="INF": not a finite number
