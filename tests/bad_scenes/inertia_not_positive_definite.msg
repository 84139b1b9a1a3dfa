inertia_not_positive_definite.xml:8: <inertial> attribute inertia="0.0004 0 0 0.021 0 -0.021": the inertia tensor is not positive definite (principal moments -0.021, 0.0004, 0.021 kg·m²)
