topology_unconnected_link.xml:10: link 'loose' is not the child of any joint; every link but the base 'base' needs a parent joint
