// Gait clock and per-leg phases, as walk-these-ways defines them (reference-facts §5): one clock g ∈ [0, 1) advanced by
// the gait frequency, four foot phases offset from it by (p, o, b), a stance/swing remapping by the stance ratio
// (duty factor) d, and the smooth desired-contact signal C(t) built from normal CDFs (σ = 0.07).
//
// Foot order everywhere in builtin/: FL, FR, RL, RR (RobotConfig::foot_frames).
#pragma once

#include <array>

namespace locobench::policies::builtin {

inline constexpr int kNumFeet = 4;

enum class Gait { kTrot, kPace, kBound, kPronk };

// WTW phase offsets (p, o, b) of a named gait: trot (0.5, 0, 0), pace (0, 0, 0.5), bound (0, 0.5, 0), pronk (0, 0, 0).
std::array<double, 3> GaitPhaseOffsets(Gait gait);

// Raw phase of foot `foot` ∈ [0, 1) for clock g and offsets (p, o, b):
// FL = g + p + o + b, FR = g + o, RL = g + b, RR = g + p (all mod 1).
double FootPhase(double clock, const std::array<double, 3>& offsets, int foot);

// WTW stance/swing remapping: stance t ∈ [0, d) maps to t' ∈ [0, 0.5), swing t ∈ [d, 1) to t' ∈ [0.5, 1).
double RemapPhase(double t, double stance_ratio);

// Desired contact C(t') = Φ(t')(1 − Φ(t' − 0.5)) + Φ(t' − 1)(1 − Φ(t' − 1.5)), Φ the normal CDF with std `sigma`;
// t' is the remapped phase. About 1 in stance (t' < 0.5), about 0 in swing, smooth across the switches.
double DesiredContact(double remapped_phase, double sigma = 0.07);

struct FootSchedule {
  double phase = 0.0;            // raw phase t ∈ [0, 1)
  double remapped_phase = 0.0;   // t' ∈ [0, 1)
  bool stance = true;            // t < d
  double progress = 0.0;         // fraction of the current stance or swing that has elapsed, ∈ [0, 1)
  double desired_contact = 1.0;  // C(t')
};

// The clock. Per-episode state: Reset() at episode start, Advance() once per control step.
class GaitScheduler {
 public:
  void Reset(double clock = 0.0);
  // g ← (g + dt·f) mod 1.
  void Advance(double dt_s, double frequency_hz);
  double clock() const { return clock_; }

  std::array<FootSchedule, kNumFeet> Evaluate(const std::array<double, 3>& offsets, double stance_ratio,
                                              double contact_sigma = 0.07) const;

 private:
  double clock_ = 0.0;
};

}  // namespace locobench::policies::builtin
