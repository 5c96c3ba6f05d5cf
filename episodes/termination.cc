#include "episodes/termination.h"

#include <algorithm>

#include "episodes/observe.h"
#include "metrics/foot_contact.h"
#include "terrains/heightfield.h"

namespace locobench::episodes {

using metrics::Termination;

TerminationRules::TerminationRules(const robots::RobotModel& model) : model_(&model), bounds_(BoundsFor(model)) {
  // robot.json names URDF links; merged ones map to their body.
  for (const std::string& name : model.config().termination.contact_links) {
    if (const auto frame = model.FindFrame(name)) {
      terminal_links_.push_back(model.frames()[static_cast<size_t>(*frame)].link);
    }
  }
}

Termination TerminationRules::Check(const robots::RobotState& s, const terrains::Heightfield* terrain,
                                    std::string* detail) const {
  if (!s.IsFinite()) {
    *detail = "the simulation state became non-finite";
    return Termination::kDiverged;
  }
  if (std::string crossed = CheckDivergence(bounds_, *model_, s, terrain); !crossed.empty()) {
    *detail = "diverged: " + crossed;
    return Termination::kDiverged;
  }
  for (int link : s.links_in_ground_contact) {
    if (std::find(terminal_links_.begin(), terminal_links_.end(), link) != terminal_links_.end()) {
      *detail = model_->links()[static_cast<size_t>(link)].name + " touched the ground";
      return Termination::kContact;
    }
  }
  if (terrain) {
    // Past the last sample there is no ground: a foot over the edge is a step into the void, not a fall.
    const Eigen::Vector2d low = terrain->origin_m(), high = low + terrain->size_m();
    const auto outside = [&](const Eigen::Vector3d& p) {
      return p.x() < low.x() || p.y() < low.y() || p.x() > high.x() || p.y() > high.y();
    };
    for (size_t foot = 0; foot < 4; ++foot) {
      if (!outside(s.p_WF[foot])) continue;
      *detail = "foot " + std::string(metrics::kFootNames[foot]) + " left the terrain tile at (" +
                std::to_string(s.p_WF[foot].x()) + ", " + std::to_string(s.p_WF[foot].y()) + ") m";
      return Termination::kLeftTerrain;
    }
    if (outside(s.p_WB)) {
      *detail = "the base left the terrain tile at (" + std::to_string(s.p_WB.x()) + ", " + std::to_string(s.p_WB.y()) +
                ") m";
      return Termination::kLeftTerrain;
    }
  }
  const auto& rules = model_->config().termination;
  if (s.tilt_rad() > rules.max_tilt_rad) {
    *detail = "tilt " + std::to_string(s.tilt_rad()) + " rad over the limit";
    return Termination::kTilt;
  }
  const double height_m = s.p_WB.z() - GroundHeight(terrain, s.p_WB.x(), s.p_WB.y());
  if (height_m < rules.min_base_height_m) {
    *detail = "base " + std::to_string(height_m) + " m above the ground, under the limit";
    return Termination::kBaseHeight;
  }
  return Termination::kNone;
}

}  // namespace locobench::episodes
