limit_formula_period.xml:15: <formula> attribute period="1e308": beyond the limit of 100000 s for times and periods
