// The replay's robot as triangles (reports/replay_geometry.h): closed, outward-wound solids of the right size, and a
// robot's parts placed in their link frames.
#include "reports/replay_geometry.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <utility>

#include "robots/robot_loader.h"
#include "tests/temp_dir.h"

namespace locobench::reports {
namespace {

constexpr double kPi = 3.14159265358979323846;

Eigen::Vector3d At(const ReplayPart& part, int i) {
  const auto& v = part.vertices_L[static_cast<size_t>(i)];
  return Eigen::Vector3d(v[0], v[1], v[2]);
}

// Signed volume by the divergence theorem: the solid's volume when the surface is closed and wound outward.
double SignedVolume(const ReplayPart& part) {
  double volume = 0.0;
  for (const auto& t : part.triangles) volume += At(part, t[0]).dot(At(part, t[1]).cross(At(part, t[2]))) / 6.0;
  return volume;
}

// Every edge is used once in each direction: the surface is closed and consistently wound.
void ExpectClosed(const ReplayPart& part) {
  std::map<std::pair<int, int>, int> edges;
  for (const auto& t : part.triangles) {
    for (int k = 0; k < 3; ++k) ++edges[{t[k], t[(k + 1) % 3]}];
  }
  for (const auto& [edge, count] : edges) {
    EXPECT_EQ(count, 1) << edge.first << "→" << edge.second;
    EXPECT_EQ(edges.count({edge.second, edge.first}), 1u) << edge.first << "→" << edge.second << " has no twin";
  }
}

TEST(ReplayGeometryTest, ABoxIsTwelveOutwardTrianglesOverItsEightCorners) {
  const ReplayPart box = BoxPart(Eigen::Vector3d(0.4, 0.2, 0.1));
  ASSERT_EQ(box.vertices_L.size(), 8u);
  ASSERT_EQ(box.triangles.size(), 12u);
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d v = At(box, i);
    EXPECT_NEAR(std::abs(v.x()), 0.2, 1e-7);
    EXPECT_NEAR(std::abs(v.y()), 0.1, 1e-7);
    EXPECT_NEAR(std::abs(v.z()), 0.05, 1e-7);
  }
  for (const auto& t : box.triangles) {  // each normal points away from the centre, along one axis
    const Eigen::Vector3d a = At(box, t[0]), b = At(box, t[1]), c = At(box, t[2]);
    const Eigen::Vector3d n = (b - a).cross(c - a).normalized();
    EXPECT_GT(n.dot(a + b + c), 0.0);
    EXPECT_NEAR(n.cwiseAbs().maxCoeff(), 1.0, 1e-6);
  }
  ExpectClosed(box);
  EXPECT_NEAR(SignedVolume(box), 0.4 * 0.2 * 0.1, 1e-8);
}

TEST(ReplayGeometryTest, ACylinderIsAClosedPrismAlongZ) {
  const ReplayPart cylinder = CylinderPart(0.05, 0.2);
  ExpectClosed(cylinder);
  // A regular n-gon prism inscribed in the cylinder: (n/2) r² sin(2π/n) L.
  const int n = kRoundSegments;
  EXPECT_NEAR(SignedVolume(cylinder), 0.5 * n * 0.05 * 0.05 * std::sin(2 * kPi / n) * 0.2, 1e-8);
  for (const auto& v : cylinder.vertices_L) EXPECT_NEAR(std::abs(v[2]), 0.1, 1e-7);
}

TEST(ReplayGeometryTest, ASphereIsAClosedPolyhedronInscribedInIt) {
  const ReplayPart sphere = SpherePart(0.03);
  ExpectClosed(sphere);
  for (const auto& v : sphere.vertices_L) EXPECT_NEAR(Eigen::Vector3d(v[0], v[1], v[2]).norm(), 0.03, 1e-7);
  const double volume = SignedVolume(sphere), ball = 4.0 / 3.0 * kPi * 0.03 * 0.03 * 0.03;
  EXPECT_LT(volume, ball);
  EXPECT_GT(volume, 0.9 * ball);  // 16 × 8 facets keep within 10 %
}

TEST(ReplayGeometryTest, Go1PartsAreItsVisualShapesInTheirLinkFrames) {
  const robots::RobotModel model = robots::LoadRobot("go1");
  const ReplayRobot robot = MakeReplayRobot(model);
  EXPECT_TRUE(robot.warnings.empty());
  ASSERT_EQ(robot.link_names.size(), model.links().size());
  size_t shapes = 0;
  for (const robots::Link& link : model.links())
    shapes += (link.visuals.empty() ? link.collisions : link.visuals).size();
  ASSERT_EQ(robot.parts.size(), shapes);
  // The trunk's box: centred on its X_LG, with the URDF's size.
  const int trunk = *model.FindLink(model.links()[0].name);
  const robots::Geometry& g =
      (model.links()[0].visuals.empty() ? model.links()[0].collisions : model.links()[0].visuals).front();
  ASSERT_EQ(g.kind, robots::Geometry::Kind::kBox);
  const ReplayPart& part = robot.parts.front();
  EXPECT_EQ(part.link, trunk);
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (size_t i = 0; i < part.vertices_L.size(); ++i) centre += At(part, static_cast<int>(i)) / 8.0;
  EXPECT_LT((centre - g.X_LG.translation()).norm(), 1e-6);
  EXPECT_NEAR(SignedVolume(part), g.box_size_m.prod(), 1e-7);
}

TEST(ReplayGeometryTest, AVisualMeshIsReadAsTrianglesAndAnUnreadableOneIsAWarning) {
  const std::filesystem::path dir = locobench::testing::UniqueTempDir("replay-geometry");
  std::ofstream(dir / "cube.obj") << "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
                                     "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n";
  const auto urdf = [&](const std::string& mesh) {
    return R"(<?xml version="1.0"?>
<robot name="meshy">
  <link name="base">
    <inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
    <visual><origin xyz="0 0 0.5"/><geometry><mesh filename=")" +
           mesh + R"(" scale="0.1 0.2 0.3"/></geometry></visual>
    <collision><geometry><sphere radius="0.05"/></geometry></collision>
  </link>
</robot>
)";
  };
  std::ofstream(dir / "good.urdf") << urdf("cube.obj");
  std::ofstream(dir / "bad.urdf") << urdf("missing.obj");
  robots::LoadOptions options;
  options.load_visual_meshes = false;  // as the runner loads robots: the replay reads the mesh itself
  const ReplayRobot good = MakeReplayRobot(robots::LoadRobot((dir / "good.urdf").string(), options));
  ASSERT_EQ(good.parts.size(), 1u);
  EXPECT_EQ(good.parts[0].triangles.size(), 12u);
  EXPECT_NEAR(SignedVolume(good.parts[0]), 0.1 * 0.2 * 0.3, 1e-8);
  for (const auto& v : good.parts[0].vertices_L) EXPECT_GE(v[2], 0.5 - 1e-6);  // the visual's origin applied
  EXPECT_TRUE(good.warnings.empty());

  options.warn = [](const std::string&) {};
  const ReplayRobot bad = MakeReplayRobot(robots::LoadRobot((dir / "bad.urdf").string(), options));
  EXPECT_TRUE(bad.parts.empty());
  ASSERT_EQ(bad.warnings.size(), 1u);
  // The loader did not resolve it (robots/mesh_loader.h: missing and outside the roots read alike).
  EXPECT_EQ(bad.warnings[0].rfind("base: mesh : not found", 0), 0u) << bad.warnings[0];
}

}  // namespace
}  // namespace locobench::reports
