density_with_mass.xml:8: <inertial> takes either density or mass (with com and inertia), not both
