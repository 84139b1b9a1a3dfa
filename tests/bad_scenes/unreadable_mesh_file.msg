unreadable_mesh_file.xml:7: <mesh> attribute file="meshes/garbage.stl": 'meshes/garbage.stl': cannot read it: Failed to determine STL storage representation for meshes/garbage.stl.
