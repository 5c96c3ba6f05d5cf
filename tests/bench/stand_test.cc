// Standing in Bullet: our robots for 10 s to the criteria, the corpus robots for 5 s, and determinism.
#include "bench/stand.h"

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>

#include "../robots/test_paths.h"
#include "robots/robot_loader.h"
#include "terrains/terrain_registry.h"

namespace locobench::bench {
namespace {

constexpr double kDeg = M_PI / 180.0;

robots::RobotModel Load(const std::string& robot) {
  robots::LoadOptions options;
  options.load_visual_meshes = false;
  return robots::LoadRobot(robot, options);
}

void ExpectStood(const robots::RobotModel& model, const StandReport& report) {
  SCOPED_TRACE(model.name());
  EXPECT_FALSE(report.diverged);
  EXPECT_LT(report.max_tilt_rad, 5.0 * kDeg);
  EXPECT_NEAR(report.base_height_mean_m, report.nominal_base_height_m, 0.15 * report.nominal_base_height_m);
  EXPECT_NEAR(report.base_height_min_m, report.nominal_base_height_m, 0.15 * report.nominal_base_height_m);
  for (size_t foot = 0; foot < 4; ++foot) {
    EXPECT_EQ(report.foot_contact_fraction[foot], 1.0) << "foot " << foot;
  }
  // The feet carry the robot's weight (contact forces are read out correctly).
  double total_N = 0.0;
  for (double f : report.final_foot_force_N) total_N += f;
  EXPECT_NEAR(total_N, model.total_mass_kg() * 9.81, 0.02 * model.total_mass_kg() * 9.81);
  EXPECT_TRUE(report.other_links_in_contact.empty());
  EXPECT_TRUE(report.stood());
}

TEST(StandTest, Go1AndAsk1StandTenSecondsOnFourFeet) {
  for (const std::string name : {"go1", "ask1"}) {
    const robots::RobotModel model = Load(name);
    StandOptions options;
    options.seconds = 10.0;
    ExpectStood(model, RunStand(model, options));
  }
}

// The corpus URDFs with a bent-knee standing pose (tests/robots/data/corpus/*/robot.json; ANYmal C needs Kp 80 /
// Kd 2, the gains legged_gym uses for it: at Kp 20 its 50 kg sag onto the shanks).
TEST(StandTest, CorpusRobotsStandFiveSeconds) {
  if (!testing::HaveSharedCorpus()) GTEST_SKIP() << "../shared/urdf-corpus not present";
  for (const std::string name : {"go1", "a1", "go2", "anymal_c"}) {
    const robots::RobotModel model = Load(std::string(LOCOBENCH_SOURCE_DIR) + "/tests/robots/data/corpus/" + name);
    StandOptions options;
    options.seconds = 5.0;
    ExpectStood(model, RunStand(model, options));
  }
}

// The bare corpus URDFs in their zero pose (straight legs), as a user would first try them: no NaN, no explosion.
TEST(StandTest, BareCorpusUrdfsStayFinite) {
  if (!testing::HaveSharedCorpus()) GTEST_SKIP() << "../shared/urdf-corpus not present";
  robots::LoadOptions options;
  options.package_dirs = testing::CorpusPackages();
  options.load_visual_meshes = false;
  for (const auto& robot : testing::CorpusRobots()) {
    SCOPED_TRACE(robot.name);
    const robots::RobotModel model = robots::LoadRobot(testing::SharedDir() + "/urdf-corpus/" + robot.urdf, options);
    StandOptions stand;
    stand.seconds = 5.0;
    double max_speed_mps = 0.0;
    const StandReport report = RunStand(model, stand, [&](const robots::RobotState& s) {
      max_speed_mps = std::max(max_speed_mps, s.v_WB_W.norm());
    });
    EXPECT_FALSE(report.diverged);
    EXPECT_LT(max_speed_mps, 5.0);  // falling over from 0.5 m is ~3 m/s at most; more is an explosion
  }
}

// Issue 3: Go1 holding its stance on rough ground (random_uniform, d = 0.2: ±3.6 cm noise) stays up.
TEST(StandTest, Go1StandsOnRoughTerrain) {
  const robots::RobotModel model = Load("go1");
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    SCOPED_TRACE(seed);
    terrains::TerrainSpec spec;
    spec.type = "random_uniform";
    spec.difficulty = 0.2;
    const terrains::Heightfield terrain = terrains::MakeTerrain(spec, seed);
    StandOptions options;
    options.seconds = 10.0;
    options.terrain = &terrain;
    const StandReport report = RunStand(model, options);
    EXPECT_FALSE(report.diverged);
    EXPECT_LT(report.max_tilt_rad, 10.0 * kDeg);
    EXPECT_GT(report.base_height_min_m, 0.75 * report.nominal_base_height_m);
    EXPECT_TRUE(report.other_links_in_contact.empty());
  }
}

TEST(StandTest, TwoRunsGiveBitIdenticalTrajectories) {
  const robots::RobotModel model = Load("go1");
  StandOptions options;
  options.seconds = 2.0;
  std::vector<double> runs[2];
  for (auto& run : runs) {
    RunStand(model, options, [&run](const robots::RobotState& s) {
      run.insert(run.end(), s.p_WB.data(), s.p_WB.data() + 3);
      run.insert(run.end(), s.R_WB.coeffs().data(), s.R_WB.coeffs().data() + 4);
      run.insert(run.end(), s.v_WB_W.data(), s.v_WB_W.data() + 3);
      run.insert(run.end(), s.q.data(), s.q.data() + s.q.size());
      run.insert(run.end(), s.qd.data(), s.qd.data() + s.qd.size());
      run.insert(run.end(), s.foot_normal_force_N.begin(), s.foot_normal_force_N.end());
    });
  }
  ASSERT_EQ(runs[0].size(), runs[1].size());
  ASSERT_GT(runs[0].size(), 1000u);
  EXPECT_EQ(std::memcmp(runs[0].data(), runs[1].data(), runs[0].size() * sizeof(double)), 0);
}

}  // namespace
}  // namespace locobench::bench
