// Mesh files (STL, DAE, OBJ, anything assimp reads) and URDF mesh URIs.
#pragma once

#include <Eigen/Core>
#include <array>
#include <map>
#include <string>
#include <vector>

namespace locobench::robots {

// A URDF mesh filename → the regular file it names, inside the allowed roots: the URDF's folder and the package
// folders. `package://NAME/rest` resolves against package_dirs[NAME], other relative paths against the URDF's folder;
// absolute paths and `file://` URIs are taken as they are. The result, with symbolic links and `..` resolved, must be
// a regular file under one of the roots: a URDF cannot make locobench read /etc/passwd. Throws std::runtime_error
// naming an unknown package, and kMeshNotFound for a file that is missing or outside the roots alike, so that the
// error does not tell whether a file exists elsewhere.
inline constexpr const char* kMeshNotFound =
    "no such mesh file inside the URDF's folder or a package folder (meshes elsewhere are refused)";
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
