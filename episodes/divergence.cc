#include "episodes/divergence.h"

#include <cmath>
#include <cstdio>

#include "terrains/heightfield.h"

namespace locobench::episodes {
namespace {

std::string Crossed(const std::string& quantity, double value, double bound, const char* unit) {
  char text[256];
  std::snprintf(text, sizeof text, "%s %.4g %s > %.4g %s", quantity.c_str(), value, unit, bound, unit);
  return text;
}

}  // namespace

DivergenceBounds BoundsFor(const robots::RobotModel& model) {
  const double length_m = model.config().nominal_base_height_m;
  DivergenceBounds bounds;
  bounds.base_rate_radps = bounds.base_speed_mps / length_m;
  bounds.joint_speed_radps = 2.0 * bounds.base_speed_mps / length_m;
  bounds.height_above_terrain_m = 10.0 * length_m;
  bounds.depth_below_terrain_m = length_m;
  return bounds;
}

std::string CheckDivergence(const DivergenceBounds& bounds, const robots::RobotModel& model,
                            const robots::RobotState& s, const terrains::Heightfield* terrain) {
  const double speed_mps = s.v_WB_W.norm();
  if (speed_mps > bounds.base_speed_mps) return Crossed("base speed", speed_mps, bounds.base_speed_mps, "m/s");
  const double rate_radps = s.w_WB_W.norm();
  if (rate_radps > bounds.base_rate_radps) {
    return Crossed("base angular speed", rate_radps, bounds.base_rate_radps, "rad/s");
  }
  for (const robots::Joint& joint : model.joints()) {
    const double qd = std::abs(s.qd[joint.q_index]);
    if (qd > bounds.joint_speed_radps) {
      return Crossed(joint.name + " speed", qd, bounds.joint_speed_radps, "rad/s");
    }
  }
  const double highest_m = terrain ? terrain->max_height_m() : 0.0;
  const double lowest_m = terrain ? terrain->min_height_m() : 0.0;
  if (s.p_WB.z() - highest_m > bounds.height_above_terrain_m) {
    return Crossed("base height above the terrain's highest point", s.p_WB.z() - highest_m,
                   bounds.height_above_terrain_m, "m");
  }
  if (lowest_m - s.p_WB.z() > bounds.depth_below_terrain_m) {
    return Crossed("base depth below the terrain's lowest point", lowest_m - s.p_WB.z(), bounds.depth_below_terrain_m,
                   "m");
  }
  return "";
}

}  // namespace locobench::episodes
