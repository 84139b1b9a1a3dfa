formula_does_not_parse.xml:16: <formula> attribute x="sin(t": the formula does not parse: Missing parenthesis
