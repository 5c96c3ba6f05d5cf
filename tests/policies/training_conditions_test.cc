#include "policies/training_conditions.h"

#include <gtest/gtest.h>

#include "common/error.h"

namespace locobench::policies {
namespace {

using nlohmann::json;

TrainingConditions Parse(const json& j) { return ParseTrainingConditions(JsonValue(j, "policy.json", "training")); }

std::string ErrorOf(const json& j) {
  try {
    Parse(j);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(TrainingConditions, TheGaitOverlaysTheDefaultsAndRangesReadBack) {
  const TrainingConditions t = Parse({{"gait", {{"frequency_hz", 2.5}, {"swing_height_m", 0.1}}},
                                      {"command_ranges", {{"vx_mps", {-0.4, 1.0}}, {"swing_height_m", {0.1, 0.25}}}}});
  const GaitCommand gait = PackageGait(t);
  EXPECT_EQ(gait.frequency_hz, 2.5);
  EXPECT_EQ(gait.swing_height_m, 0.1);
  EXPECT_EQ(gait.stance_ratio, GaitCommand{}.stance_ratio);  // not set: the default
  EXPECT_EQ(t.command_ranges.at("vx_mps"), (std::array<double, 2>{-0.4, 1.0}));
  EXPECT_EQ(Parse(TrainingConditionsToJson(t)).command_ranges, t.command_ranges);
  EXPECT_EQ(Parse(TrainingConditionsToJson(t)).gait, t.gait);
}

TEST(TrainingConditions, BadFieldsAreErrorsNamingThem) {
  EXPECT_NE(ErrorOf({{"gait", {{"frequency_hz", 50.0}}}}).find("training.gait.frequency_hz"), std::string::npos);
  EXPECT_NE(ErrorOf({{"gait", {{"speed", 1.0}}}}).find("training.gait"), std::string::npos);
  EXPECT_NE(ErrorOf({{"command_ranges", {{"vx_mps", {1.0, 0.0}}}}})
                .find("training.command_ranges.vx_mps: must be [low, high] with low <= high"),
            std::string::npos)
      << ErrorOf({{"command_ranges", {{"vx_mps", {1.0, 0.0}}}}});
  EXPECT_NE(ErrorOf({{"command_ranges", {{"vz_mps", {0.0, 1.0}}}}}).find("training.command_ranges"), std::string::npos);
  EXPECT_NE(ErrorOf({{"command_ranges", {{"vx_mps", {0.0}}}}}).find("training.command_ranges.vx_mps"),
            std::string::npos);
  EXPECT_NE(ErrorOf({{"contract", {}}}).find("training"), std::string::npos);
}

TEST(TrainingConditions, WhatLiesOutsideTheRangesIsNamedOnce) {
  const TrainingConditions t = Parse({{"command_ranges",
                                       {{"vx_mps", {0.2, 0.8}},
                                        {"yaw_rate_radps", {-0.5, 0.5}},
                                        {"frequency_hz", {2.5, 2.5}},
                                        {"swing_height_m", {0.1, 0.25}}}}});
  GaitCommand gait;
  gait.frequency_hz = 2.5;
  gait.swing_height_m = 0.3;
  EXPECT_EQ(OutsideTrainedRanges(t, gait),
            (std::vector<std::string>{"swing_height_m 0.3 outside the trained [0.1, 0.25]"}));
  gait.swing_height_m = 0.25;
  EXPECT_TRUE(OutsideTrainedRanges(t, gait).empty());  // the ends are in range
  std::vector<CommandSegment> schedule{{0.0, {0.5, 0.0, 0.0}},
                                       {5.0, {1.0, 0.0, 0.9}},
                                       {10.0, {1.0, 0.0, 0.0}},
                                       {15.0, {0.5, 0.0, 2.0}, 0.3}};  // a heading segment: its yaw rate not checked
  EXPECT_EQ(OutsideTrainedRanges(t, schedule),
            (std::vector<std::string>{"vx_mps 1 (from 5 s) outside the trained [0.2, 0.8]",
                                      "yaw_rate_radps 0.9 (from 5 s) outside the trained [-0.5, 0.5]",
                                      "vx_mps 1 (from 10 s) outside the trained [0.2, 0.8]"}));
  EXPECT_TRUE(OutsideTrainedRanges(TrainingConditions{}, schedule).empty());  // no ranges, nothing to check
}

}  // namespace
}  // namespace locobench::policies
