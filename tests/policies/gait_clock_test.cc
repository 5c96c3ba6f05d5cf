// Gait clock and phases against the walk-these-ways formulas (go1_gym/envs/base/legged_robot.py).
#include <gtest/gtest.h>

#include <cmath>

#include "policies/gait_clock.h"

namespace locobench::policies {
namespace {

TEST(GaitClock, FootPhasesFollowWtwOffsets) {
  // FL = g + p + o + b, FR = g + o, RL = g + b, RR = g + p.
  const std::array<double, 3> pob{0.3, 0.2, 0.1};
  const double g = 0.25;
  EXPECT_NEAR(FootPhase(g, pob, 0), 0.85, 1e-12);
  EXPECT_NEAR(FootPhase(g, pob, 1), 0.45, 1e-12);
  EXPECT_NEAR(FootPhase(g, pob, 2), 0.35, 1e-12);
  EXPECT_NEAR(FootPhase(g, pob, 3), 0.55, 1e-12);
  EXPECT_NEAR(FootPhase(0.9, pob, 0), 0.5, 1e-12);  // wraps mod 1
}

TEST(GaitClock, NamedGaitsPairTheRightFeet) {
  auto phases = [](Gait gait) {
    std::array<double, 4> p{};
    for (int i = 0; i < 4; ++i) p[static_cast<size_t>(i)] = FootPhase(0.1, GaitPhaseOffsets(gait), i);
    return p;
  };
  const auto trot = phases(Gait::kTrot);  // diagonals together: FL+RR, FR+RL
  EXPECT_NEAR(trot[0], trot[3], 1e-12);
  EXPECT_NEAR(trot[1], trot[2], 1e-12);
  EXPECT_NEAR(std::abs(trot[0] - trot[1]), 0.5, 1e-12);
  const auto pace = phases(Gait::kPace);  // sides together: FL+RL, FR+RR
  EXPECT_NEAR(pace[0], pace[2], 1e-12);
  EXPECT_NEAR(pace[1], pace[3], 1e-12);
  EXPECT_NEAR(std::abs(pace[0] - pace[1]), 0.5, 1e-12);
  const auto bound = phases(Gait::kBound);  // front and rear pairs
  EXPECT_NEAR(bound[0], bound[1], 1e-12);
  EXPECT_NEAR(bound[2], bound[3], 1e-12);
  EXPECT_NEAR(std::abs(bound[0] - bound[2]), 0.5, 1e-12);
  const auto pronk = phases(Gait::kPronk);
  for (int i = 1; i < 4; ++i) EXPECT_NEAR(pronk[static_cast<size_t>(i)], pronk[0], 1e-12);
}

TEST(GaitClock, StanceRatioRemapping) {
  // t < d: t' = 0.5 t / d; else t' = 0.5 + 0.5 (t − d) / (1 − d).
  const double d = 0.6;
  EXPECT_NEAR(RemapPhase(0.0, d), 0.0, 1e-12);
  EXPECT_NEAR(RemapPhase(0.3, d), 0.25, 1e-12);
  EXPECT_NEAR(RemapPhase(0.6, d), 0.5, 1e-12);
  EXPECT_NEAR(RemapPhase(0.8, d), 0.75, 1e-12);
  EXPECT_NEAR(RemapPhase(0.5, 0.5), 0.5, 1e-12);
}

TEST(GaitClock, DesiredContactIsSmoothStanceIndicator) {
  // Mid-stance ≈ 1, mid-swing ≈ 0, exactly 1/2 (to 1e-4) at the switches, with σ = 0.07.
  EXPECT_NEAR(DesiredContact(0.25), 1.0, 1e-3);
  EXPECT_NEAR(DesiredContact(0.75), 0.0, 1e-3);
  EXPECT_NEAR(DesiredContact(0.5), 0.5, 1e-3);
  EXPECT_NEAR(DesiredContact(0.0), 0.5, 1e-3);
  // Φ(t)(1 − Φ(t − 0.5)) + Φ(t − 1)(1 − Φ(t − 1.5)) at t' = 0.4, written out with erf.
  auto Phi = [](double x) { return 0.5 * (1.0 + std::erf(x / (0.07 * std::sqrt(2.0)))); };
  const double t = 0.4;
  EXPECT_NEAR(DesiredContact(t), Phi(t) * (1 - Phi(t - 0.5)) + Phi(t - 1) * (1 - Phi(t - 1.5)), 1e-12);
}

TEST(GaitClock, EvaluateGaitGivesEachFootItsPhase) {
  const auto feet = EvaluateGait(0.1, GaitPhaseOffsets(Gait::kTrot), 0.5);
  EXPECT_TRUE(feet[1].stance);   // FR at 0.1
  EXPECT_FALSE(feet[0].stance);  // FL at 0.6
  EXPECT_NEAR(feet[1].progress, 0.2, 1e-12);
  EXPECT_NEAR(feet[0].progress, 0.2, 1e-12);
  EXPECT_GT(feet[1].desired_contact, 0.9);
  EXPECT_LT(feet[0].desired_contact, 0.1);
  EXPECT_DOUBLE_EQ(feet[1].desired_contact, DesiredContact(RemapPhase(0.1, 0.5)));
  EXPECT_DOUBLE_EQ(feet[0].remapped_phase, 0.6);
}

TEST(GaitClock, AdvancesByFrequencyFromTheFirstStepWithoutAStandTime) {
  GaitClock clock;
  clock.Reset(0.0, 0.02);
  const GaitTiming timing{2.0, GaitPhaseOffsets(Gait::kTrot), 0.5};
  clock.Step(timing);
  EXPECT_TRUE(clock.running());
  EXPECT_NEAR(clock.clock(), 0.04, 1e-12);  // the first step advances, then reads: g = dt·f
  for (int k = 1; k < 10; ++k) clock.Step(timing);
  EXPECT_NEAR(clock.clock(), 0.4, 1e-12);  // 0.2 s at 2 Hz
  for (int k = 0; k < 40; ++k) clock.Step(timing);
  EXPECT_NEAR(clock.clock(), 0.0, 1e-9);  // a whole number of cycles later
}

TEST(GaitClock, StandsUntilTheStartTimeThenWalks) {
  for (const double dt : {0.005, 0.02}) {
    GaitClock clock;
    clock.Reset(0.5, dt);
    const GaitTiming timing{3.0, GaitPhaseOffsets(Gait::kTrot), 0.5};
    const long start_steps = std::lround(0.5 / dt);
    for (long k = 0; k < start_steps; ++k) {
      const auto& feet = clock.Step(timing);
      ASSERT_FALSE(clock.running()) << "step " << k;
      for (const FootSchedule& foot : feet) {
        EXPECT_TRUE(foot.stance);
        EXPECT_EQ(foot.desired_contact, 1.0);
      }
    }
    clock.Step(timing);
    EXPECT_TRUE(clock.running());
    EXPECT_NEAR(clock.clock(), dt * 3.0, 1e-12);
    // Frequencies may change between steps (commands are resampled): the clock integrates them.
    clock.Step({2.0, GaitPhaseOffsets(Gait::kTrot), 0.5});
    EXPECT_NEAR(clock.clock(), dt * 5.0, 1e-12);
  }
}

TEST(GaitClock, ResetStartsOver) {
  GaitClock clock;
  clock.Reset(0.0, 0.02);
  for (int k = 0; k < 7; ++k) clock.Step({2.0, GaitPhaseOffsets(Gait::kTrot), 0.5});
  clock.Reset(0.04, 0.02);
  EXPECT_FALSE(clock.running());
  EXPECT_EQ(clock.clock(), 0.0);
  clock.Step({2.0, GaitPhaseOffsets(Gait::kTrot), 0.5});
  clock.Step({2.0, GaitPhaseOffsets(Gait::kTrot), 0.5});
  EXPECT_FALSE(clock.running());
  clock.Step({2.0, GaitPhaseOffsets(Gait::kTrot), 0.5});
  EXPECT_TRUE(clock.running());
}

}  // namespace
}  // namespace locobench::policies
