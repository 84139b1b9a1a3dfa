periodic_keyframes_jump.xml:18: <keyframes> period="4": the last keyframe must repeat the pose of the first (line 17), or the motion jumps where it repeats
