// URDF (urdfdom) → the link/joint/frame tree of a RobotModel, with fixed joints merged away.
#pragma once

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "robots/robot_model.h"

namespace locobench::robots {

struct UrdfTree {
  std::vector<Link> links;    // parents first; links[0] is the root (floating base)
  std::vector<Joint> joints;  // movable joints in q order (depth-first, children in urdfdom's order)
  std::vector<Frame> frames;  // one per URDF link
};

// Mass rules: a negative mass is an error anywhere; a zero mass is allowed on a link that a fixed joint merges into
// another (a massless frame); after merging, every body must have positive mass and a positive-definite inertia.
UrdfTree ImportUrdf(const std::string& urdf_path, const std::map<std::string, std::string>& package_dirs,
                    bool load_visual_meshes, const std::function<void(const std::string&)>& warn);

}  // namespace locobench::robots
