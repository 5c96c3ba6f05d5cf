#include "policies/gait_clock.h"

#include <cmath>

#include "common/error.h"

namespace locobench::policies {
namespace {

double Wrap01(double x) {
  double y = x - std::floor(x);
  // floor() of a tiny negative number can give exactly 1.0 after the subtraction.
  return y >= 1.0 ? 0.0 : y;
}

double NormalCdf(double x, double sigma) { return 0.5 * std::erfc(-x / (sigma * std::sqrt(2.0))); }

}  // namespace

std::array<double, 3> GaitPhaseOffsets(Gait gait) {
  switch (gait) {
    case Gait::kTrot:
      return {0.5, 0.0, 0.0};
    case Gait::kPace:
      return {0.0, 0.0, 0.5};
    case Gait::kBound:
      return {0.0, 0.5, 0.0};
    case Gait::kPronk:
      return {0.0, 0.0, 0.0};
  }
  LOCO_DEMAND(false, "unknown gait");
}

double FootPhase(double clock, const std::array<double, 3>& offsets, int foot) {
  const double p = offsets[0], o = offsets[1], b = offsets[2];
  switch (foot) {
    case 0:
      return Wrap01(clock + p + o + b);  // FL
    case 1:
      return Wrap01(clock + o);  // FR
    case 2:
      return Wrap01(clock + b);  // RL
    case 3:
      return Wrap01(clock + p);  // RR
  }
  LOCO_DEMAND(false, "foot index out of range");
}

double RemapPhase(double t, double stance_ratio) {
  LOCO_DEMAND(stance_ratio > 0.0 && stance_ratio < 1.0, "stance ratio must be in (0, 1)");
  t = Wrap01(t);
  if (t < stance_ratio) return 0.5 * t / stance_ratio;
  return 0.5 + 0.5 * (t - stance_ratio) / (1.0 - stance_ratio);
}

double DesiredContact(double remapped_phase, double sigma) {
  const double t = remapped_phase;
  return NormalCdf(t, sigma) * (1.0 - NormalCdf(t - 0.5, sigma)) +
         NormalCdf(t - 1.0, sigma) * (1.0 - NormalCdf(t - 1.5, sigma));
}

std::array<FootSchedule, kNumFeet> EvaluateGait(double clock, const std::array<double, 3>& offsets, double stance_ratio,
                                                double contact_sigma) {
  std::array<FootSchedule, kNumFeet> out;
  for (int i = 0; i < kNumFeet; ++i) {
    FootSchedule& s = out[static_cast<size_t>(i)];
    s.phase = FootPhase(clock, offsets, i);
    s.remapped_phase = RemapPhase(s.phase, stance_ratio);
    s.stance = s.phase < stance_ratio;
    s.progress = s.stance ? s.phase / stance_ratio : (s.phase - stance_ratio) / (1.0 - stance_ratio);
    s.desired_contact = DesiredContact(s.remapped_phase, contact_sigma);
  }
  return out;
}

void GaitClock::Reset(double start_time_s, double control_dt_s) {
  LOCO_DEMAND(control_dt_s > 0.0, "the control period must be positive");
  control_dt_s_ = control_dt_s;
  // A start within a millionth of a step of a step's time begins at that step, whatever rounding the division did.
  start_steps_ = start_time_s > 0.0 ? static_cast<long>(std::ceil(start_time_s / control_dt_s - 1e-6)) : 0;
  steps_ = 0;
  running_ = false;
  clock_ = 0.0;
  schedule_.fill(FootSchedule{});
}

const std::array<FootSchedule, kNumFeet>& GaitClock::Step(const GaitTiming& timing) {
  running_ = steps_ >= start_steps_;
  ++steps_;
  if (!running_) {
    schedule_.fill(FootSchedule{});
    return schedule_;
  }
  clock_ = Wrap01(clock_ + control_dt_s_ * timing.frequency_hz);
  schedule_ = EvaluateGait(clock_, timing.phase_offsets, timing.stance_ratio, timing.contact_sigma);
  return schedule_;
}

}  // namespace locobench::policies
