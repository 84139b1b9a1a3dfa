planar_base_heading_as_y.xml:65: <planar_base> attribute y="heading": joint 'heading' must be prismatic
