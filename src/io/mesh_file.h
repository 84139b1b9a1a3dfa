// tvplan io — triangle meshes from files (anything assimp reads: STL, OBJ, PLY, COLLADA, ...).
#pragma once

#include <string>

#include "model/model.h"

namespace tvplan::io_detail {

/// Reads every triangle of the file at `path`, walking assimp's node tree and applying each
/// node's transform (COLLADA keeps its <unit> and up axis there, not in the vertices), then
/// multiplies the vertices by `scale`. Returns false with a reason in `why` when the file is
/// missing, empty, unreadable or holds no triangles.
bool read_mesh_file(const std::string& path, double scale, TriangleMesh& mesh, std::string& why);

}  // namespace tvplan::io_detail
