wrong_enumeration.xml:10: <joint> attribute type="rotary": expected one of revolute, prismatic
