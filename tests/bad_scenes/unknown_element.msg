unknown_element.xml:9: unknown element <colour> in <link> (allowed: box, cylinder, sphere, mesh, inertial, collision_centre)
