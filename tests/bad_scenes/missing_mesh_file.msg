missing_mesh_file.xml:7: <mesh> attribute file="meshes/missing.stl": 'meshes/missing.stl': file not found
