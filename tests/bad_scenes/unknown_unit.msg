unknown_unit.xml:4: <units> attribute length="inch": expected one of m, cm, mm
