// Mesh files (STL, DAE, OBJ, anything assimp reads) and URDF mesh URIs.
#pragma once

#include <Eigen/Core>
#include <array>
#include <map>
#include <string>
#include <vector>

namespace locobench::robots {

// A URDF mesh filename → a filesystem path. `package://NAME/rest` resolves against package_dirs[NAME];
// `file://` and absolute paths are used as they are; other paths are relative to the URDF's folder.
// Returns an empty string when a package is not known.
std::string ResolveMeshUri(const std::string& uri, const std::string& urdf_dir,
                           const std::map<std::string, std::string>& package_dirs);

// All vertices of all meshes in the file, node transforms applied, multiplied by scale [m].
// Throws std::runtime_error with assimp's reason when the file cannot be read or holds no vertices.
std::vector<Eigen::Vector3d> LoadMeshVertices(const std::string& path, const Eigen::Vector3d& scale);

// The same file as triangles (for drawing it): vertices as LoadMeshVertices gives them, and per triangle three
// indices into them, counter-clockwise seen from outside as the file has them.
struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;  // [m]
  std::vector<std::array<int, 3>> triangles;
};
TriangleMesh LoadMeshTriangles(const std::string& path, const Eigen::Vector3d& scale);

}  // namespace locobench::robots
