// When an episode ends early: robot.json's termination rules (bodies whose ground contact ends it, tilt limit, minimum
// base height above the terrain) and a non-finite state.
#pragma once

#include <string>
#include <vector>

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
  std::vector<int> terminal_links_;  // model links whose ground contact ends the episode
};

}  // namespace locobench::episodes
