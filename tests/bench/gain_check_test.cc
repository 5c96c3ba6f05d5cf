// The gain stability check as users meet it (issue 16): robot inspect prints each joint's margin, robot stand and run
// warn once per robot naming the joint, its gains, its limit and what to change, --strict refuses with exit 2; the
// Solo12-sized robot at Kp 3 / Kd 0.2 is over the limit and diverges, at Kd 0.05 it is under it and stands; the
// shipped robots pass.
#include "bench/gain_check.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "common/error.h"
#include "robots/robot_loader.h"
#include "shell.h"
#include "tests/solo_sized_robot.h"
#include "tests/temp_dir.h"

namespace locobench::bench {
namespace {

using testing::Locobench;

std::string SoloSized(double kp, double kd) {
  return locobench::testing::WriteSoloSizedRobot(locobench::testing::UniqueTempDir("gain-check"), kp, kd);
}

robots::RobotModel Load(const std::string& robot) {
  robots::LoadOptions options;
  options.load_visual_meshes = false;
  return robots::LoadRobot(robot, options);
}

size_t Count(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(GainCheckTest, TheShippedRobotsPass) {
  for (const char* robot : {"go1", "ask1"}) {
    EXPECT_EQ(GainStabilityWarning(Load(std::string(LOCOBENCH_SOURCE_DIR) + "/robots/" + robot), 0.005), "") << robot;
  }
}

TEST(GainCheckTest, TheWarningNamesJointGainsLimitAndRemedy) {
  const std::string warning = GainStabilityWarning(Load(SoloSized(3.0, 0.2)), 0.005);
  EXPECT_NE(warning.find("solo_sized: the PD gains are unstable at dt 0.005 s: joint "), std::string::npos) << warning;
  EXPECT_NE(warning.find("_KFE"), std::string::npos) << warning;
  EXPECT_NE(warning.find("at kp 3, kd 0.2"), std::string::npos) << warning;
  EXPECT_NE(warning.find("at this kp kd must stay below 0.13, this kd is over the limit at any kp: lower robot.json's "
                         "pd_gains"),
            std::string::npos)
      << warning;
  EXPECT_EQ(GainStabilityWarning(Load(SoloSized(3.0, 0.05)), 0.005), "");
  // A smaller physics step makes the same gains stable.
  EXPECT_EQ(GainStabilityWarning(Load(SoloSized(3.0, 0.2)), 0.001), "");
  // Motor strength scales the gains: Kd 0.11 is 0.85 of the limit, 1.11 of it at strength 1.3.
  const robots::RobotModel near = Load(SoloSized(3.0, 0.11));
  EXPECT_EQ(GainStabilityWarning(near, 0.005, 1.0), "");
  EXPECT_NE(GainStabilityWarning(near, 0.005, 1.3).find("(robot.json's gains at motor strength 1.3)"),
            std::string::npos);
}

TEST(GainCheckTest, StrictRefusesOnRobotJsonsGains) {
  const std::string robot_json = SoloSized(3.0, 0.2);
  std::ostringstream warn;
  try {
    CheckGainStability(Load(robot_json), 0.005, 1.0, true, warn);
    FAIL() << "no error";
  } catch (const InputError& error) {
    EXPECT_EQ(error.file(), robot_json);
    EXPECT_EQ(error.field(), "pd_gains");
  }
  CheckGainStability(Load(robot_json), 0.005, 1.0, false, warn);
  EXPECT_EQ(warn.str().rfind("warning: solo_sized: the PD gains are unstable", 0), 0u) << warn.str();
}

TEST(GainCheckTest, InspectPrintsTheMargins) {
  auto r = Locobench("robot inspect " + SoloSized(3.0, 0.2));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("PD stability at dt 0.005 s (explicit PD, semi-implicit Euler, docs/robots.md): ratio 1.5"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("UNSTABLE (>= 1)"), std::string::npos) << r.output;
  for (const char* knee : {"FL_KFE", "FR_KFE", "HL_KFE", "HR_KFE"}) {
    const size_t row = r.output.find(std::string("  ") + knee + " ", r.output.find("PD stability"));
    ASSERT_NE(row, std::string::npos) << knee;
    EXPECT_NE(r.output.substr(row, r.output.find('\n', row) - row).find("UNSTABLE"), std::string::npos) << knee;
  }
  r = Locobench("robot inspect " + SoloSized(3.0, 0.05));
  EXPECT_EQ(r.output.find("UNSTABLE"), std::string::npos) << r.output;
  r = Locobench("robot inspect go1 --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("\"kd_max\""), std::string::npos);
  EXPECT_EQ(Count(r.output, "\"stable\": true"), 13u);  // 12 joints and the robot
}

// The issue's `robot stand`: a base height of 297,088 m and "stood 10.0 s" before; now a warning, a divergence named
// in the report, and exit 1 (did not stand); --strict refuses before simulating (exit 2).
TEST(GainCheckTest, StandWarnsReportsDivergedAndStrictRefuses) {
  const std::string robot_json = SoloSized(3.0, 0.2);
  auto r = Locobench("robot stand " + robot_json);
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_EQ(Count(r.output, "warning: solo_sized: the PD gains are unstable"), 1u) << r.output;
  EXPECT_NE(r.output.find(": diverged: "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("verdict: DIVERGED"), std::string::npos) << r.output;
  r = Locobench("robot stand " + robot_json + " --strict");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(robot_json + ": pd_gains: solo_sized: the PD gains are unstable"), std::string::npos)
      << r.output;
  EXPECT_EQ(r.output.find("verdict"), std::string::npos) << r.output;
  r = Locobench("robot stand " + SoloSized(3.0, 0.05) + " --strict --seconds 3");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output.find("warning"), std::string::npos) << r.output;
}

// run warns once per robot (not per episode) and its episodes end diverged, not fell; --strict refuses (exit 2).
TEST(GainCheckTest, RunWarnsOncePerRobotAndStrictRefuses) {
  const auto dir = locobench::testing::UniqueTempDir("gain-check-run");
  const std::string robot_json = SoloSized(3.0, 0.2);
  const std::string suite = (dir / "suite.json").string();
  std::ofstream(suite) << R"({"schema_version": 1, "name": "unstable", "robots": [")" << robot_json
                       << R"("], "policies": ["builtin:stand"], "terrains": [{"type": "flat"}],
    "commands": [{"name": "still"}], "seeds": {"first": 0, "count": 2}, "episode_length_s": 2, "traces": "none"})";
  auto r = Locobench("run " + suite + " --out " + (dir / "out").string() + " --jobs 2 --quiet");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(Count(r.output, "warning: solo_sized: the PD gains are unstable"), 1u) << r.output;
  std::ifstream results(dir / "out" / "results.json");
  const std::string text((std::istreambuf_iterator<char>(results)), std::istreambuf_iterator<char>());
  EXPECT_EQ(Count(text, "\"status\": \"diverged\""), 2u) << text.substr(0, 2000);
  r = Locobench("run " + suite + " --out " + (dir / "strict").string() + " --strict --quiet");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("pd_gains"), std::string::npos) << r.output;
}

// Gains within the limit at motor strength 1 but not at the strongest motor a suite draws (randomisation or sweep).
TEST(GainCheckTest, RunChecksTheStrongestMotor) {
  const auto dir = locobench::testing::UniqueTempDir("gain-check-strength");
  const std::string robot_json = SoloSized(3.0, 0.11);
  for (const std::string strength : {R"("randomisation": {"motor_strength": [0.9, 1.3]})",
                                     R"("sweeps": [{"parameter": "motor_strength", "values": [1.0, 1.3]}])"}) {
    const std::string suite = (dir / "suite.json").string();
    std::ofstream(suite) << R"({"schema_version": 1, "name": "strong", "robots": [")" << robot_json
                         << R"("], "policies": ["builtin:stand"], "terrains": [{"type": "flat"}],
      "commands": [{"name": "still"}], "seeds": {"first": 0, "count": 1}, "episode_length_s": 1, "traces": "none", )"
                         << strength << "}";
    const auto r = Locobench("run " + suite + " --out " + (dir / "out").string() + " --strict --quiet");
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("at motor strength 1.3"), std::string::npos) << r.output;
  }
}

}  // namespace
}  // namespace locobench::bench
