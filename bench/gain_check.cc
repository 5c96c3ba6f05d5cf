#include "bench/gain_check.h"

#include <algorithm>
#include <cstdio>

#include "common/error.h"
#include "sim/pd_stability.h"

namespace locobench::bench {

std::string GainStabilityWarning(const robots::RobotModel& model, double dt_s, double motor_strength) {
  const robots::RobotConfig& config = model.config();
  const sim::GainMargins margins =
      sim::PdStabilityMargins(model, motor_strength * config.kp, motor_strength * config.kd, dt_s);
  if (margins.stable() || margins.joints.empty()) return "";
  const auto worst = std::max_element(margins.joints.begin(), margins.joints.end(),
                                      [](const auto& a, const auto& b) { return a.ratio < b.ratio; });
  char text[512];
  std::snprintf(text, sizeof text,
                "%s: the PD gains are unstable at dt %g s: joint %s (effective inertia %.3g kg m^2) at kp %g, kd %g "
                "is %.2f times its limit; ",
                model.name().c_str(), dt_s, worst->joint.c_str(), worst->inertia_kgm2, worst->kp, worst->kd,
                worst->ratio);
  std::string warning = text;
  if (motor_strength != 1.0) {
    std::snprintf(text, sizeof text, "(robot.json's gains at motor strength %g) ", motor_strength);
    warning += text;
  }
  const auto limit = [&](const char* gain, double max, const char* other) {
    if (max <= 0.0) return std::string("this ") + other + " is over the limit at any " + gain;
    std::snprintf(text, sizeof text, "at this %s %s must stay below %.3g", other, gain, max);
    return std::string(text);
  };
  warning += limit("kd", worst->kd_max, "kp") + ", " + limit("kp", worst->kp_max, "kd") +
             ": lower robot.json's pd_gains (kd first) or the physics dt (the limits grow as dt shrinks)";
  std::string others;
  for (const sim::JointGainMargin& m : margins.joints) {
    if (!m.stable() && &m != &*worst) others += (others.empty() ? "" : ", ") + m.joint;
  }
  if (!others.empty()) warning += "; also over the limit: " + others;
  return warning;
}

void CheckGainStability(const robots::RobotModel& model, double dt_s, double motor_strength, bool strict,
                        std::ostream& warn) {
  const std::string warning = GainStabilityWarning(model, dt_s, motor_strength);
  if (warning.empty()) return;
  if (strict) {
    const robots::RobotConfig& config = model.config();
    throw InputError(config.robot_json_path.empty() ? config.urdf_path : config.robot_json_path, "pd_gains",
                     warning + " (--strict)");
  }
  warn << "warning: " << warning << "\n";
}

double LargestMotorStrength(const Suite& suite) {
  double largest = suite.randomisation.motor_strength_max;
  for (const Sweep& sweep : suite.sweeps) {
    if (sweep.parameter != "motor_strength") continue;
    for (double value : sweep.values) largest = std::max(largest, value);
  }
  return largest;
}

}  // namespace locobench::bench
