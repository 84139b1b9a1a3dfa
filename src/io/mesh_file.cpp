#include "io/mesh_file.h"

#include <assimp/cimport.h>
#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <array>
#include <cctype>
#include <map>
#include <filesystem>
#include <memory>
#include <system_error>

#include "io/input_file.h"
#include "io/limits.h"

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

bool states_its_unit(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext == ".dae";
}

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
  if (const std::string bad = check_input_file(path, limits::kMeshFileBytes, "mesh file"); !bad.empty()) {
    why = "the file " + bad;  // e.g. "the file is 300 MiB, over the limit of 256 MiB for a mesh file"
    return false;
  }
  // assimp's C interface (an Importer with these properties inside, the same import): the
  // tvplan executable resolves it from libassimp on the first mesh file instead of at start-up
  // (src/cli/assimp_loader.cpp; issue 21 item 2).
  const std::unique_ptr<aiPropertyStore, void (*)(aiPropertyStore*)> properties(aiCreatePropertyStore(),
                                                                              aiReleasePropertyStore);
  // assimp turns COLLADA's up_axis into a rotation to its own Y-up convention. Robot models
  // are Z-up like tvplan's world, so keep the file's axes as written (as ROS tools do).
  aiSetImportPropertyInteger(properties.get(), AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, 1);
  const std::unique_ptr<const aiScene, void (*)(const aiScene*)> imported(
      aiImportFileExWithProperties(path.c_str(), aiProcess_Triangulate | aiProcess_JoinIdenticalVertices, nullptr,
                                   properties.get()),
      aiReleaseImport);
  const aiScene* scene = imported.get();
  if (scene == nullptr || scene->mRootNode == nullptr) {
    why = std::string("cannot read it: ") + aiGetErrorString();
    return false;
  }
  TriangleMesh raw;
  collect(*scene, *scene->mRootNode, aiMatrix4x4(), scale, raw);
  // aiProcess_JoinIdenticalVertices keeps vertices apart whose normals differ, and STL stores
  // a normal per facet: weld vertices at exactly the same position so that a closed surface
  // shares its corners (one vertex per corner of a box, not one per facet).
  TriangleMesh result;
  std::map<std::array<double, 3>, int> index;
  std::vector<int> remap(raw.vertices.size());
  for (std::size_t v = 0; v < raw.vertices.size(); ++v) {
    const Eigen::Vector3d& p = raw.vertices[v];
    const auto [it, inserted] = index.emplace(std::array<double, 3>{p.x(), p.y(), p.z()}, static_cast<int>(result.vertices.size()));
    if (inserted) result.vertices.push_back(p);
    remap[v] = it->second;
  }
  for (const Eigen::Vector3i& t : raw.triangles) {
    const Eigen::Vector3i w(remap[t[0]], remap[t[1]], remap[t[2]]);
    if (w[0] != w[1] && w[1] != w[2] && w[0] != w[2]) result.triangles.push_back(w);  // drop triangles welded to a line
  }
  if (result.triangles.empty()) {
    why = "it holds no triangles";
    return false;
  }
  mesh = std::move(result);
  return true;
}

}  // namespace tvplan::io_detail
