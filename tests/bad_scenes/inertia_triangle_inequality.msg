inertia_triangle_inequality.xml:8: <inertial> attribute inertia="0.001 0 0 0.001 0 0.021": the principal moments 0.001, 0.001, 0.021 kg·m² violate the triangle inequality of a rigid body
