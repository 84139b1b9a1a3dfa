// tvplan io — triangle meshes from files (anything assimp reads: STL, OBJ, PLY, COLLADA, ...).
#pragma once

#include <string>

#include "model/model.h"

namespace tvplan::io_detail {

/// True for formats whose files state their length unit and whose vertices assimp delivers in
/// metres (COLLADA: assimp applies <unit meter="..."> in the root node transform). Other formats
/// (STL, OBJ, PLY, ...) carry no unit.
bool states_its_unit(const std::string& path);

/// Reads every triangle of the file at `path`, walking assimp's node tree and applying each
/// node's transform (COLLADA keeps its <unit> there, not in the vertices), then multiplies the
/// vertices by `scale`. COLLADA's up_axis is ignored: the file's axes are used as written. Returns false with a reason in `why` when the file is
/// missing, empty, unreadable or holds no triangles.
bool read_mesh_file(const std::string& path, double scale, TriangleMesh& mesh, std::string& why);

}  // namespace tvplan::io_detail
