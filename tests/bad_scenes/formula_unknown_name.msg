formula_unknown_name.xml:16: <formula> attribute y="speed*t": unknown name 'speed' (a formula may use t [s], pi and muparser's functions)
