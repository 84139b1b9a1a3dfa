mesh_without_triangles.xml:7: <mesh> attribute file="meshes/points.obj": 'meshes/points.obj': it holds no triangles
