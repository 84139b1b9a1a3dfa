keyframes_not_increasing.xml:19: <keyframe> attribute t="2": not after the previous keyframe's t="3"
