// The gait clock: one clock g ∈ [0, 1) advanced by the gait frequency, four foot phases offset from it by (p, o, b), a
// stance/swing remapping by the stance ratio (duty factor) d, and the smooth desired-contact signal C(t) built from
// normal CDFs (σ = 0.07), as walk-these-ways defines them (go1_gym/envs/base/legged_robot.py, _step_contact_targets).
//
// One clock for everyone who needs the gait's timing: builtin:trot drives its feet by it, a neural policy's gait_clock
// input is read from it, and the episode engine scores contact_schedule_agreement against it. They all follow the
// one start rule of GaitClock, so a policy that follows the commanded gait and the schedule it is scored against agree
// step for step.
//
// Foot order everywhere: FL, FR, RL, RR (RobotConfig::foot_frames).
#pragma once

#include <array>

namespace locobench::policies {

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

// The feet's schedule at clock value g.
std::array<FootSchedule, kNumFeet> EvaluateGait(double clock, const std::array<double, 3>& offsets, double stance_ratio,
                                                double contact_sigma = 0.07);

// What the clock needs of a gait at one control step.
struct GaitTiming {
  double frequency_hz = 2.0;
  std::array<double, 3> phase_offsets{0.5, 0.0, 0.0};
  double stance_ratio = 0.5;
  double contact_sigma = 0.07;
};

// The clock of one episode (per-episode state). The start rule, the same for every user:
//   control steps are counted from the episode's first one (k = 0); during the first
//   start_steps = ⌈start_time_s / control_dt_s⌉ steps the clock holds at g = 0 and every foot is in stance with desired
//   contact 1 (standing); from step start_steps on, each step first advances the clock, g ← (g + dt·f) mod 1, then
//   reads it. So the first walking step sees g = dt·f, and a policy with no stand time walks from its first step.
class GaitClock {
 public:
  void Reset(double start_time_s, double control_dt_s);
  // One control step: the feet's schedule for this step (see the start rule).
  const std::array<FootSchedule, kNumFeet>& Step(const GaitTiming& timing);

  bool running() const { return running_; }  // false while standing (before the start)
  double clock() const { return clock_; }    // g of the last Step
  const std::array<FootSchedule, kNumFeet>& schedule() const { return schedule_; }

 private:
  double control_dt_s_ = 0.02;
  long start_steps_ = 0;
  long steps_ = 0;
  bool running_ = false;
  double clock_ = 0.0;
  std::array<FootSchedule, kNumFeet> schedule_{};
};

}  // namespace locobench::policies
