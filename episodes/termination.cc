#include "episodes/termination.h"

#include <algorithm>

#include "episodes/observe.h"

namespace locobench::episodes {

using metrics::Termination;

TerminationRules::TerminationRules(const robots::RobotModel& model) : model_(&model) {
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
  for (int link : s.links_in_ground_contact) {
    if (std::find(terminal_links_.begin(), terminal_links_.end(), link) != terminal_links_.end()) {
      *detail = model_->links()[static_cast<size_t>(link)].name + " touched the ground";
      return Termination::kContact;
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
