wrong_value_type.xml:8: <inertial> attribute mass="heavy": not a number
