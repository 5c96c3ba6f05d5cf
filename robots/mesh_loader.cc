#include "robots/mesh_loader.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <filesystem>
#include <stdexcept>

namespace locobench::robots {

std::string ResolveMeshUri(const std::string& uri, const std::string& urdf_dir,
                           const std::map<std::string, std::string>& package_dirs) {
  static const std::string kPackage = "package://";
  static const std::string kFile = "file://";
  if (uri.rfind(kPackage, 0) == 0) {
    const std::string rest = uri.substr(kPackage.size());
    const size_t slash = rest.find('/');
    const std::string package = rest.substr(0, slash);
    const auto it = package_dirs.find(package);
    if (it == package_dirs.end()) return "";
    return (std::filesystem::path(it->second) / (slash == std::string::npos ? "" : rest.substr(slash + 1))).string();
  }
  if (uri.rfind(kFile, 0) == 0) return uri.substr(kFile.size());
  const std::filesystem::path path(uri);
  if (path.is_absolute()) return uri;
  return (std::filesystem::path(urdf_dir) / path).lexically_normal().string();
}

namespace {

void CollectVertices(const aiScene& scene, const aiNode& node, const aiMatrix4x4& X_parent,
                     std::vector<Eigen::Vector3d>* vertices) {
  const aiMatrix4x4 X = X_parent * node.mTransformation;
  for (unsigned m = 0; m < node.mNumMeshes; ++m) {
    const aiMesh& mesh = *scene.mMeshes[node.mMeshes[m]];
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
      const aiVector3D p = X * mesh.mVertices[v];
      vertices->emplace_back(p.x, p.y, p.z);
    }
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c) CollectVertices(scene, *node.mChildren[c], X, vertices);
}

}  // namespace

std::vector<Eigen::Vector3d> LoadMeshVertices(const std::string& path, const Eigen::Vector3d& scale) {
  if (!std::filesystem::is_regular_file(path)) throw std::runtime_error("file not found: " + path);
  Assimp::Importer importer;
  // URDF meshes are in the file's own axes: Collada's up-axis conversion would rotate them away from what ROS
  // tools (and the URDF author) see. Collada unit scales are still applied.
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  const aiScene* scene = importer.ReadFile(path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices);
  if (scene == nullptr || scene->mRootNode == nullptr) {
    throw std::runtime_error("cannot read mesh " + path + ": " + importer.GetErrorString());
  }
  std::vector<Eigen::Vector3d> vertices;
  CollectVertices(*scene, *scene->mRootNode, aiMatrix4x4(), &vertices);
  if (vertices.empty()) throw std::runtime_error("mesh has no vertices: " + path);
  for (Eigen::Vector3d& v : vertices) v = v.cwiseProduct(scale);
  return vertices;
}

}  // namespace locobench::robots
