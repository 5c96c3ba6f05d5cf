// When an episode ends early: a non-finite state or one past the physical bounds (episodes/divergence.h), both
// diverged and checked first, so that a blow-up is never charged to the policy as a fall; then robot.json's
// termination rules (bodies whose ground contact ends it, tilt limit, minimum base height above the terrain).
#pragma once

#include <string>
#include <vector>

#include "episodes/divergence.h"
#include "metrics/episode_record.h"
#include "robots/robot_model.h"
#include "robots/robot_state.h"

namespace locobench::terrains {
class Heightfield;
}

namespace locobench::episodes {

class TerminationRules {
 public:
  explicit TerminationRules(const robots::RobotModel& model);
  // kNone while the episode goes on; otherwise the reason, with `detail` saying what happened.
  metrics::Termination Check(const robots::RobotState& state, const terrains::Heightfield* terrain,
                             std::string* detail) const;

 private:
  const robots::RobotModel* model_;
  DivergenceBounds bounds_;
  std::vector<int> terminal_links_;  // model links whose ground contact ends the episode
};

}  // namespace locobench::episodes
