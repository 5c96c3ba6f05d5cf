// legged_gym's command curriculum rule: the v_x range widens by the step at both ends when the tracking reward is
// above the fraction, is clipped to the limits (low end ≤ 0, high end ≥ 0), and stays otherwise.
#include <gtest/gtest.h>

#include "train/command_curriculum.h"

namespace locobench::train {
namespace {

CommandCurriculumConfig LeggedGym() {
  CommandCurriculumConfig c;
  c.enabled = true;
  c.vx_limits_mps = {-1.0, 1.5};
  return c;
}

void ExpectRange(const Range& r, double lo, double hi) {
  EXPECT_DOUBLE_EQ(r.lo, lo);
  EXPECT_DOUBLE_EQ(r.hi, hi);
}

TEST(CommandCurriculumTest, WidensByTheStepAboveTheFractionOnly) {
  const CommandCurriculumConfig c = LeggedGym();
  ExpectRange(NextVxRange({-0.4, 0.6}, 0.81, c), -0.9, 1.1);
  ExpectRange(NextVxRange({-0.4, 0.6}, 0.80, c), -0.4, 0.6);  // legged_gym's test is strictly greater
  ExpectRange(NextVxRange({-0.4, 0.6}, 0.2, c), -0.4, 0.6);
}

TEST(CommandCurriculumTest, ClipsToTheLimitsAndAcrossZeroAsLeggedGym) {
  const CommandCurriculumConfig c = LeggedGym();
  ExpectRange(NextVxRange({-0.9, 1.3}, 0.9, c), -1.0, 1.5);
  ExpectRange(NextVxRange({-1.0, 1.5}, 0.9, c), -1.0, 1.5);  // at the limits: stays
  // A forward-only range reaches back through zero, its low end clipped to ≤ 0 (np.clip(lo − 0.5, −max, 0)).
  ExpectRange(NextVxRange({0.2, 0.5}, 0.9, c), -0.3, 1.0);
  CommandCurriculumConfig forward_only = c;
  forward_only.vx_limits_mps = {0.0, 2.0};
  ExpectRange(NextVxRange({0.2, 0.5}, 0.9, forward_only), 0.0, 1.0);
}

TEST(CommandCurriculumTest, DisabledNeverWidens) {
  CommandCurriculumConfig c = LeggedGym();
  c.enabled = false;
  ExpectRange(NextVxRange({-0.4, 0.6}, 1.0, c), -0.4, 0.6);
}

}  // namespace
}  // namespace locobench::train
