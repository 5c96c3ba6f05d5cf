// The robot of a 3D replay as triangles in its link frames: each link's visual shapes (its collision shapes when it
// has none), boxes, cylinders and spheres tessellated here and meshes read through assimp (robots/mesh_loader.h).
// The page only poses each link (reports/replay_frames.h); it never needs to know a URDF shape.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "robots/robot_model.h"

namespace locobench::reports {

// One shape of one link, in that link's frame L.
struct ReplayPart {
  int link = -1;                                 // index into RobotModel::links()
  std::vector<std::array<float, 3>> vertices_L;  // [m]
  std::vector<std::array<int, 3>> triangles;     // counter-clockwise seen from outside
};

struct ReplayRobot {
  std::vector<std::string> link_names;  // RobotModel::links() order: the pose frames follow it
  std::vector<ReplayPart> parts;
  std::vector<std::string> warnings;  // shapes that could not be drawn (an unreadable mesh), with the reason
};

// Segments around a cylinder and a sphere's meridians; the sphere has half as many parallels.
inline constexpr int kRoundSegments = 16;

ReplayPart BoxPart(const Eigen::Vector3d& size_m);
ReplayPart CylinderPart(double radius_m, double length_m);  // along z, centred
ReplayPart SpherePart(double radius_m);

// Every link's shapes, placed in its link frame (Geometry::X_LG applied).
ReplayRobot MakeReplayRobot(const robots::RobotModel& model);

}  // namespace locobench::reports
