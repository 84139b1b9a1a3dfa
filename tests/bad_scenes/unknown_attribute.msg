unknown_attribute.xml:7: unknown attribute 'colour' of <box> (allowed: size, xyz, rpy)
