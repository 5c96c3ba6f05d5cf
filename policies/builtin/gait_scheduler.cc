#include "policies/builtin/gait_scheduler.h"

#include <cmath>

#include "common/error.h"

namespace locobench::policies::builtin {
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

void GaitScheduler::Reset(double clock) { clock_ = Wrap01(clock); }

void GaitScheduler::Advance(double dt_s, double frequency_hz) { clock_ = Wrap01(clock_ + dt_s * frequency_hz); }

std::array<FootSchedule, kNumFeet> GaitScheduler::Evaluate(const std::array<double, 3>& offsets,
                                                           double stance_ratio, double contact_sigma) const {
  std::array<FootSchedule, kNumFeet> out;
  for (int i = 0; i < kNumFeet; ++i) {
    FootSchedule& s = out[static_cast<size_t>(i)];
    s.phase = FootPhase(clock_, offsets, i);
    s.remapped_phase = RemapPhase(s.phase, stance_ratio);
    s.stance = s.phase < stance_ratio;
    s.progress = s.stance ? s.phase / stance_ratio : (s.phase - stance_ratio) / (1.0 - stance_ratio);
    s.desired_contact = DesiredContact(s.remapped_phase, contact_sigma);
  }
  return out;
}

}  // namespace locobench::policies::builtin
