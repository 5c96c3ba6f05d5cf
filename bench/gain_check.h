// The robot's PD gains (robot.json pd_gains) against the explicit PD's stability limit at the physics step
// (sim/pd_stability.h): what `robot stand` and `run` say before they simulate, and what --strict refuses.
#pragma once

#include <ostream>
#include <string>

#include "bench/suite.h"
#include "robots/robot_model.h"

namespace locobench::bench {

// Empty when the gains robot.json's pd_gains times `motor_strength` (the factor randomisation puts on every torque)
// are within the limit; else one line naming the worst joint, its gains, its limits and what to change, and the other
// joints over theirs.
std::string GainStabilityWarning(const robots::RobotModel& model, double dt_s, double motor_strength = 1.0);

// Writes the warning (if any) to `warn` as "warning: ..."; with `strict` throws InputError on robot.json's pd_gains
// instead (the command exits 2).
void CheckGainStability(const robots::RobotModel& model, double dt_s, double motor_strength, bool strict,
                        std::ostream& warn);

// The largest motor strength the suite's randomisation or a motor_strength sweep gives an episode.
double LargestMotorStrength(const Suite& suite);

}  // namespace locobench::bench
