differential_drive_without_heading.xml:28: <planar_base>: a differential drive needs a heading joint (its heading follows the direction of travel)
