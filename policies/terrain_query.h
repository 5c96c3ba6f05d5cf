// Privileged terrain access for policies that plan footholds (ObsTerm::kTerrainMap): the terrain's height at
// any point near the base, where the height scan (kHeightScan) gives only 187 points 0.1 m apart. Only a simulator
// has this; builtin:trot reads it in its perceptive mode (docs/trot.md), and no policy meant for a real robot may.
//
// Points and heights are in the yaw-aligned base frame H: origin at the base origin, x along the base heading
// projected onto the ground, z up along world z. The query keeps a pointer to the episode's heightfield (immutable,
// shared) and a copy of the base pose of one control step, so it is valid for the step it was filled in.
#pragma once

#include <Eigen/Core>

namespace locobench::terrains {
class Heightfield;
}

namespace locobench::policies {

class TerrainQuery {
 public:
  // Not filled: available() is false.
  TerrainQuery() = default;
  // terrain: nullptr for flat ground at world z = 0. p_WB: base origin in the world [m]; yaw_rad: base heading.
  TerrainQuery(const terrains::Heightfield* terrain, const Eigen::Vector3d& p_WB, double yaw_rad);

  bool available() const { return available_; }
  // z in H of the terrain surface at the point p_H (x, y in H) [m]: h_W(p_W) − z_WB, negative under a standing robot
  // (the same quantity as the height scan's, with the opposite sign).
  double SurfaceZ_H(const Eigen::Vector2d& p_H) const;

 private:
  const terrains::Heightfield* terrain_ = nullptr;
  Eigen::Vector3d p_WB_ = Eigen::Vector3d::Zero();
  double cos_yaw_ = 1.0, sin_yaw_ = 0.0;
  bool available_ = false;
};

}  // namespace locobench::policies
