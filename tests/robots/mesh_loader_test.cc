// Meshes as triangles (robots/mesh_loader.h), for the report's 3D replay: a cube written as OBJ reads back as its 8
// corners (scaled) and 12 outward triangles.
#include "robots/mesh_loader.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <fstream>

#include "tests/temp_dir.h"

namespace locobench::robots {
namespace {

TEST(MeshLoaderTest, ObjCubeReadsAsTwelveOutwardTrianglesOverItsCorners) {
  const std::string path = (testing::UniqueTempDir("mesh") / "cube.obj").string();
  std::ofstream(path) << "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
                         "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n";
  const TriangleMesh mesh = LoadMeshTriangles(path, Eigen::Vector3d(2.0, 3.0, 4.0));
  ASSERT_EQ(mesh.vertices.size(), 8u);
  ASSERT_EQ(mesh.triangles.size(), 12u);  // each quad split in two
  for (const Eigen::Vector3d& v : mesh.vertices) {
    EXPECT_TRUE(v.x() == 0.0 || v.x() == 2.0) << v.transpose();
    EXPECT_TRUE(v.y() == 0.0 || v.y() == 3.0) << v.transpose();
    EXPECT_TRUE(v.z() == 0.0 || v.z() == 4.0) << v.transpose();
  }
  // Outward winding: every triangle's normal points away from the centre, and the signed volume is the box's.
  const Eigen::Vector3d centre(1.0, 1.5, 2.0);
  double volume = 0.0;
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d &a = mesh.vertices[t[0]], &b = mesh.vertices[t[1]], &c = mesh.vertices[t[2]];
    EXPECT_GT((b - a).cross(c - a).dot((a + b + c) / 3.0 - centre), 0.0);
    volume += a.dot(b.cross(c)) / 6.0;
  }
  EXPECT_NEAR(volume, 24.0, 1e-12);
  EXPECT_EQ(LoadMeshVertices(path, Eigen::Vector3d::Ones()).size(), 8u);
}

TEST(MeshLoaderTest, AMissingFileIsNamed) {
  try {
    LoadMeshTriangles("/nonexistent/part.stl", Eigen::Vector3d::Ones());
    FAIL() << "no exception";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("/nonexistent/part.stl"), std::string::npos) << error.what();
  }
}

}  // namespace
}  // namespace locobench::robots
