wheels_on_holonomic_base.xml:29: <wheels> belong to a differential drive: give <planar_base drive="differential">
