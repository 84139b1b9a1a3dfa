#include "io/mesh_file.h"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <filesystem>
#include <system_error>

namespace tvplan::io_detail {
namespace {

void collect(const aiScene& scene, const aiNode& node, const aiMatrix4x4& X_parent, double scale, TriangleMesh& out) {
  const aiMatrix4x4 X = X_parent * node.mTransformation;
  for (unsigned m = 0; m < node.mNumMeshes; ++m) {
    const aiMesh& mesh = *scene.mMeshes[node.mMeshes[m]];
    const int offset = static_cast<int>(out.vertices.size());
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
      const aiVector3D p = X * mesh.mVertices[v];
      out.vertices.emplace_back(scale * p.x, scale * p.y, scale * p.z);
    }
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines left by aiProcess_Triangulate carry no surface
      out.triangles.emplace_back(offset + static_cast<int>(face.mIndices[0]), offset + static_cast<int>(face.mIndices[1]),
                                 offset + static_cast<int>(face.mIndices[2]));
    }
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c) collect(scene, *node.mChildren[c], X, scale, out);
}

}  // namespace

bool read_mesh_file(const std::string& path, double scale, TriangleMesh& mesh, std::string& why) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(status)) {
    why = "file not found";
    return false;
  }
  if (!std::filesystem::is_regular_file(status)) {
    why = "not a regular file";
    return false;
  }
  if (std::filesystem::file_size(path, ec) == 0 && !ec) {
    why = "the file is empty";
    return false;
  }
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices);
  if (scene == nullptr || scene->mRootNode == nullptr) {
    why = std::string("cannot read it: ") + importer.GetErrorString();
    return false;
  }
  TriangleMesh result;
  collect(*scene, *scene->mRootNode, aiMatrix4x4(), scale, result);
  if (result.triangles.empty()) {
    why = "it holds no triangles";
    return false;
  }
  mesh = std::move(result);
  return true;
}

}  // namespace tvplan::io_detail
