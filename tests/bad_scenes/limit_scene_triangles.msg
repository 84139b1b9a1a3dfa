limit_scene_triangles.xml:30: the scene's shapes need 1040396 triangles up to this <sphere>, over the limit of 1000000 per scene; use fewer segments or coarser meshes
