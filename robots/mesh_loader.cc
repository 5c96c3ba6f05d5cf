#include "robots/mesh_loader.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <filesystem>
#include <stdexcept>

#include "common/input_file.h"

namespace locobench::robots {

namespace fs = std::filesystem;

std::string ResolveMeshUri(const std::string& uri, const std::string& urdf_dir,
                           const std::map<std::string, std::string>& package_dirs) {
  static const std::string kPackage = "package://";
  static const std::string kFile = "file://";
  fs::path candidate;
  if (uri.rfind(kPackage, 0) == 0) {
    const std::string rest = uri.substr(kPackage.size());
    const size_t slash = rest.find('/');
    const std::string package = rest.substr(0, slash);
    const auto it = package_dirs.find(package);
    if (it == package_dirs.end()) {
      throw std::runtime_error("unknown package '" + package + "' (pass --package " + package + "=DIR)");
    }
    candidate = fs::path(it->second) / (slash == std::string::npos ? "" : rest.substr(slash + 1));
  } else if (uri.rfind(kFile, 0) == 0) {
    candidate = uri.substr(kFile.size());
  } else {
    candidate = fs::path(uri).is_absolute() ? fs::path(uri) : fs::path(urdf_dir) / uri;
  }
  const fs::path resolved = ResolvedPath(candidate.string());
  bool inside = IsInsideDirectory(resolved, urdf_dir);
  for (const auto& [name, dir] : package_dirs) inside = inside || IsInsideDirectory(resolved, dir);
  std::error_code error;
  if (!inside || !fs::is_regular_file(resolved, error)) throw std::runtime_error(kMeshNotFound);
  return resolved.string();
}

namespace {

// Appends every mesh under node (node transforms applied) to out; points and lines left after triangulation are
// skipped (they have no surface to draw).
void CollectMeshes(const aiScene& scene, const aiNode& node, const aiMatrix4x4& X_parent, TriangleMesh* out) {
  const aiMatrix4x4 X = X_parent * node.mTransformation;
  for (unsigned m = 0; m < node.mNumMeshes; ++m) {
    const aiMesh& mesh = *scene.mMeshes[node.mMeshes[m]];
    const int first = static_cast<int>(out->vertices.size());
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
      const aiVector3D p = X * mesh.mVertices[v];
      out->vertices.emplace_back(p.x, p.y, p.z);
    }
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices != 3) continue;
      out->triangles.push_back({first + static_cast<int>(face.mIndices[0]), first + static_cast<int>(face.mIndices[1]),
                                first + static_cast<int>(face.mIndices[2])});
    }
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c) CollectMeshes(scene, *node.mChildren[c], X, out);
}

}  // namespace

TriangleMesh LoadMeshTriangles(const std::string& path, const Eigen::Vector3d& scale) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) throw std::runtime_error("file not found: " + path);
  Assimp::Importer importer;
  // URDF meshes are in the file's own axes: Collada's up-axis conversion would rotate them away from what ROS
  // tools (and the URDF author) see. Collada unit scales are still applied.
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  const aiScene* scene = importer.ReadFile(path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices);
  if (scene == nullptr || scene->mRootNode == nullptr) {
    throw std::runtime_error("cannot read mesh " + path + ": " + importer.GetErrorString());
  }
  TriangleMesh mesh;
  CollectMeshes(*scene, *scene->mRootNode, aiMatrix4x4(), &mesh);
  if (mesh.vertices.empty()) throw std::runtime_error("mesh has no vertices: " + path);
  for (Eigen::Vector3d& v : mesh.vertices) v = v.cwiseProduct(scale);
  return mesh;
}

std::vector<Eigen::Vector3d> LoadMeshVertices(const std::string& path, const Eigen::Vector3d& scale) {
  return LoadMeshTriangles(path, scale).vertices;
}

}  // namespace locobench::robots
