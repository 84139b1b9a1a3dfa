negative_mass.xml:8: <inertial> attribute mass="-1": a mass must not be negative
