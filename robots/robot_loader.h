// Loading a RobotModel: URDF (urdfdom) + meshes (assimp) + robot.json.
//
// Errors (bad input) throw locobench::InputError naming the file, the link or joint, and the field:
//   a malformed URDF, a missing collision mesh, a non-positive mass, a non-positive-definite inertia, a robot.json
//   field of the wrong type or naming a joint the URDF lacks. A missing visual mesh is only a warning.
#pragma once

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "robots/robot_model.h"

namespace locobench::robots {

struct LoadOptions {
  // package://NAME/ → directory. Merged with (and taking precedence over) robot.json's package_dirs.
  std::map<std::string, std::string> package_dirs;
  // Folder holding robots/<name>/robot.json, for loading by name. Empty: the built-in robots/ folder.
  std::string robots_dir;
  // Read visual meshes too (vertex data is kept for collision meshes only; visuals are checked and counted).
  bool load_visual_meshes = true;
  // Receives warnings (missing visual meshes, ignored URDF features). Default: stderr.
  std::function<void(const std::string&)> warn;
};

// ROBOT is a robot name (a folder under robots/), a path to a robot.json or its folder, or a path to a URDF.
// A bare URDF gets a default RobotConfig: zero default pose, Kp 20 / Kd 0.5, and feet guessed from the leaf links
// whose names contain "foot" (FL, FR, RL, RR by the sign of their position in the zero pose).
RobotModel LoadRobot(const std::string& robot, const LoadOptions& options = {});

// The URDF alone, with the given configuration (its urdf_path and package_dirs are used; joint-indexed fields that are
// empty are filled with defaults).
RobotModel LoadUrdf(const std::string& urdf_path, RobotConfig config, const LoadOptions& options = {});

// The folder of built-in robots: robots/ of the data root (common/data_root.h).
std::string BuiltinRobotsDir();

}  // namespace locobench::robots
