empty_mesh_file.xml:7: <mesh> attribute file="meshes/empty.stl": 'meshes/empty.stl': the file is empty
