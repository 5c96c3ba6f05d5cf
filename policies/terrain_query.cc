#include "policies/terrain_query.h"

#include <cmath>

#include "terrains/heightfield.h"

namespace locobench::policies {

TerrainQuery::TerrainQuery(const terrains::Heightfield* terrain, const Eigen::Vector3d& p_WB, double yaw_rad)
    : terrain_(terrain), p_WB_(p_WB), cos_yaw_(std::cos(yaw_rad)), sin_yaw_(std::sin(yaw_rad)), available_(true) {}

double TerrainQuery::SurfaceZ_H(const Eigen::Vector2d& p_H) const {
  if (!terrain_) return -p_WB_.z();
  const double x_W = p_WB_.x() + cos_yaw_ * p_H.x() - sin_yaw_ * p_H.y();
  const double y_W = p_WB_.y() + sin_yaw_ * p_H.x() + cos_yaw_ * p_H.y();
  return terrain_->HeightAt(x_W, y_W) - p_WB_.z();
}

}  // namespace locobench::policies
