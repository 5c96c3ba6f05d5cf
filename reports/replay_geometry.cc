#include "reports/replay_geometry.h"

#include <cmath>
#include <stdexcept>

#include "robots/mesh_loader.h"

namespace locobench::reports {
namespace {

constexpr double kPi = 3.14159265358979323846;

std::array<float, 3> ToFloat(const Eigen::Vector3d& p) {
  return {static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())};
}

void AddQuad(ReplayPart* part, int a, int b, int c, int d) {  // a b c d counter-clockwise
  part->triangles.push_back({a, b, c});
  part->triangles.push_back({a, c, d});
}

ReplayPart PartOf(const robots::Geometry& g, std::vector<std::string>* warnings) {
  switch (g.kind) {
    case robots::Geometry::Kind::kBox:
      return BoxPart(g.box_size_m);
    case robots::Geometry::Kind::kCylinder:
      return CylinderPart(g.radius_m, g.length_m);
    case robots::Geometry::Kind::kSphere:
      return SpherePart(g.radius_m);
    case robots::Geometry::Kind::kMesh:
      break;
  }
  ReplayPart part;
  try {
    // The runner loads robots without their visual meshes (they are not simulated): read the file here.
    if (g.mesh_path.empty()) {
      throw std::runtime_error("not found (missing, outside the URDF's folder and packages, or an unknown package)");
    }
    const robots::TriangleMesh mesh = robots::LoadMeshTriangles(g.mesh_path, g.mesh_scale);
    for (const Eigen::Vector3d& v : mesh.vertices) part.vertices_L.push_back(ToFloat(v));
    part.triangles = mesh.triangles;
  } catch (const std::exception& error) {
    warnings->push_back(g.source_link + ": mesh " + g.mesh_path + ": " + error.what());
  }
  return part;
}

}  // namespace

ReplayPart BoxPart(const Eigen::Vector3d& size_m) {
  ReplayPart part;
  const Eigen::Vector3d h = size_m / 2.0;
  for (int i = 0; i < 8; ++i) {  // vertex i: bit 0 → +x, bit 1 → +y, bit 2 → +z
    part.vertices_L.push_back(
        ToFloat(Eigen::Vector3d((i & 1) ? h.x() : -h.x(), (i & 2) ? h.y() : -h.y(), (i & 4) ? h.z() : -h.z())));
  }
  AddQuad(&part, 0, 2, 3, 1);  // -z
  AddQuad(&part, 4, 5, 7, 6);  // +z
  AddQuad(&part, 0, 1, 5, 4);  // -y
  AddQuad(&part, 2, 6, 7, 3);  // +y
  AddQuad(&part, 0, 4, 6, 2);  // -x
  AddQuad(&part, 1, 3, 7, 5);  // +x
  return part;
}

ReplayPart CylinderPart(double radius_m, double length_m) {
  ReplayPart part;
  const int n = kRoundSegments;
  for (int side = 0; side < 2; ++side) {  // ring 0 at z = -L/2, ring 1 at +L/2
    for (int i = 0; i < n; ++i) {
      const double a = 2.0 * kPi * i / n;
      part.vertices_L.push_back(
          ToFloat({radius_m * std::cos(a), radius_m * std::sin(a), (side ? 0.5 : -0.5) * length_m}));
    }
  }
  const int bottom = 2 * n, top = 2 * n + 1;  // cap centres
  part.vertices_L.push_back(ToFloat({0.0, 0.0, -0.5 * length_m}));
  part.vertices_L.push_back(ToFloat({0.0, 0.0, 0.5 * length_m}));
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    AddQuad(&part, i, j, n + j, n + i);
    part.triangles.push_back({bottom, j, i});
    part.triangles.push_back({top, n + i, n + j});
  }
  return part;
}

ReplayPart SpherePart(double radius_m) {
  ReplayPart part;
  const int n = kRoundSegments, rings = kRoundSegments / 2;
  part.vertices_L.push_back(ToFloat({0.0, 0.0, -radius_m}));  // south pole: 0
  for (int r = 1; r < rings; ++r) {                           // parallels 1 … rings−1: n vertices each
    const double polar = kPi * r / rings;                     // from the south pole
    for (int i = 0; i < n; ++i) {
      const double a = 2.0 * kPi * i / n;
      part.vertices_L.push_back(ToFloat({radius_m * std::sin(polar) * std::cos(a),
                                         radius_m * std::sin(polar) * std::sin(a), -radius_m * std::cos(polar)}));
    }
  }
  const int north = static_cast<int>(part.vertices_L.size());
  part.vertices_L.push_back(ToFloat({0.0, 0.0, radius_m}));
  const auto at = [](int r, int i) { return 1 + (r - 1) * n + (i % n); };
  for (int i = 0; i < n; ++i) {
    part.triangles.push_back({0, at(1, i + 1), at(1, i)});
    part.triangles.push_back({north, at(rings - 1, i), at(rings - 1, i + 1)});
    for (int r = 1; r + 1 < rings; ++r) AddQuad(&part, at(r, i), at(r, i + 1), at(r + 1, i + 1), at(r + 1, i));
  }
  return part;
}

ReplayRobot MakeReplayRobot(const robots::RobotModel& model) {
  ReplayRobot robot;
  const std::vector<robots::Link>& links = model.links();
  for (size_t l = 0; l < links.size(); ++l) {
    robot.link_names.push_back(links[l].name);
    for (const robots::Geometry& g : links[l].visuals.empty() ? links[l].collisions : links[l].visuals) {
      ReplayPart part = PartOf(g, &robot.warnings);
      if (part.triangles.empty()) continue;
      part.link = static_cast<int>(l);
      for (std::array<float, 3>& v : part.vertices_L) {
        v = ToFloat(g.X_LG * Eigen::Vector3d(v[0], v[1], v[2]));
      }
      robot.parts.push_back(std::move(part));
    }
  }
  return robot;
}

}  // namespace locobench::reports
