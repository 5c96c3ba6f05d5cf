#include "train/command_sampler.h"

#include <gtest/gtest.h>

#include <cmath>

#include "common/error.h"
#include "common/velocity_command.h"

namespace locobench::train {
namespace {

TEST(CommandSamplerTest, DrawsStayInTheirRangesAndCoverThem) {
  CommandRanges r;
  r.gaits = {policies::Gait::kTrot, policies::Gait::kPace};
  Rng rng(1);
  double vx_min = 1, vx_max = -1;
  int pace = 0;
  for (int i = 0; i < 2000; ++i) {
    const LocomotionCommand c = SampleCommand(r, &rng);
    EXPECT_GE(c.velocity.vy_mps, -0.6);
    EXPECT_LE(c.velocity.vy_mps, 0.6);
    EXPECT_GE(c.gait.frequency_hz, 2.0);
    EXPECT_LE(c.gait.frequency_hz, 4.0);
    EXPECT_EQ(c.gait.stance_ratio, 0.5);
    EXPECT_GE(c.gait.body_height_m, 0.30 - 0.25);
    EXPECT_LE(c.gait.body_height_m, 0.30 + 0.15);
    EXPECT_GE(c.gait.swing_height_m, 0.03);
    EXPECT_LE(c.gait.swing_height_m, 0.35);
    vx_min = std::min(vx_min, c.velocity.vx_mps);
    vx_max = std::max(vx_max, c.velocity.vx_mps);
    if (c.gait.phase_offsets == policies::GaitPhaseOffsets(policies::Gait::kPace)) ++pace;
  }
  EXPECT_LT(vx_min, -0.99);
  EXPECT_GT(vx_max, 0.99);
  EXPECT_GT(pace, 900);
  EXPECT_LT(pace, 1100);
}

TEST(CommandSamplerTest, HeadingModeAddsAHeadingAfterTheOtherDraws) {
  CommandRanges plain, heading;
  heading.heading_command = true;
  Rng a(4), b(4);
  double lo = 10, hi = -10;
  for (int i = 0; i < 500; ++i) {
    const LocomotionCommand x = SampleCommand(plain, &a), y = SampleCommand(heading, &b);
    EXPECT_FALSE(x.heading_rad.has_value());
    ASSERT_TRUE(y.heading_rad.has_value());
    lo = std::min(lo, *y.heading_rad);
    hi = std::max(hi, *y.heading_rad);
    if (i == 0) {  // the draws before the heading are the plain mode's
      EXPECT_EQ(x.velocity.vx_mps, y.velocity.vx_mps);
      EXPECT_EQ(x.gait.swing_height_m, y.gait.swing_height_m);
    }
    a.Next();  // keep the two streams aligned: the heading took one draw
  }
  EXPECT_GE(lo, -M_PI);
  EXPECT_LT(lo, -3.0);
  EXPECT_LE(hi, M_PI);
  EXPECT_GT(hi, 3.0);
}

TEST(CommandSamplerTest, HeadingProbabilityMixesHeadingAndYawRateDraws) {
  CommandRanges mixed;
  mixed.heading_command = true;
  mixed.heading_probability = 0.3;
  Rng rng(9);
  int with_heading = 0;
  for (int i = 0; i < 2000; ++i) with_heading += SampleCommand(mixed, &rng).heading_rad.has_value() ? 1 : 0;
  EXPECT_GT(with_heading, 520);  // 600 ± 4.5 σ
  EXPECT_LT(with_heading, 680);
}

TEST(CommandSamplerTest, HeadingYawRateIsLeggedGymsClippedWrappedError) {
  EXPECT_DOUBLE_EQ(HeadingYawRate(0.4, 0.2), 0.5 * 0.2);
  EXPECT_NEAR(HeadingYawRate(M_PI - 0.1, -M_PI + 0.1), 0.5 * -0.2, 1e-12);  // the short way round, through ±π
  EXPECT_DOUBLE_EQ(HeadingYawRate(3.0, 0.0), 1.0);                          // 1.5 clipped
  EXPECT_DOUBLE_EQ(HeadingYawRate(-3.0, 0.0), -1.0);
  EXPECT_DOUBLE_EQ(HeadingYawRate(1.0, 1.0), 0.0);
}

TEST(CommandSamplerTest, SameSeedSameCommands) {
  Rng a(9), b(9);
  for (int i = 0; i < 5; ++i) {
    const LocomotionCommand x = SampleCommand(CommandRanges{}, &a), y = SampleCommand(CommandRanges{}, &b);
    EXPECT_EQ(x.velocity.vx_mps, y.velocity.vx_mps);
    EXPECT_EQ(x.gait.swing_height_m, y.gait.swing_height_m);
  }
}

TEST(CommandSamplerTest, ResamplesEveryIntervalWithinTheEpisode) {
  EXPECT_FALSE(IsResampleStep(0, 0.02, 10.0));  // the reset draws the first command
  EXPECT_FALSE(IsResampleStep(499, 0.02, 10.0));
  EXPECT_TRUE(IsResampleStep(500, 0.02, 10.0));
  EXPECT_TRUE(IsResampleStep(1000, 0.02, 10.0));
  EXPECT_THROW(SampleCommand(CommandRanges{.vx_mps = {1.0, -1.0}}, nullptr), InternalError);
}

}  // namespace
}  // namespace locobench::train
