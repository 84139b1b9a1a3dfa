topology_cycle.xml:6: link 'upper' is not connected to the base 'base': its parent joints form a cycle through links upper, lower
