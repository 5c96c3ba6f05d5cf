// The trainer's environments against evaluation: the network input training builds equals what NeuralPolicy builds
// for the exported package, value for value, on the same states; the teacher's labels reproduce its torque under the
// student's PD; the critic input's layout.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "common/random.h"
#include "episodes/episode.h"
#include "policies/builtin/builtin_policy.h"
#include "policies/gait_clock.h"
#include "policies/neural/neural_policy.h"
#include "robots/robot_loader.h"
#include "tests/temp_dir.h"
#include "train/actor_critic.h"
#include "train/student_policy.h"
#include "train/terrain_curriculum.h"
#include "train/training_config.h"
#include "train/training_environment.h"

namespace locobench::train {
namespace {

std::string TestDir() {
  return locobench::testing::UniqueTempDir(::testing::UnitTest::GetInstance()->current_test_info()->name()).string();
}

TrainingConfig SmallConfig() {
  TrainingConfig c = ParseTrainingConfig(
      nlohmann::json::parse(R"({
        "name": "test-student", "robot": "ask1", "environments": 1, "episode_length_s": 4,
        "terrains": [{"terrain": {"type": "random_uniform", "difficulty": 0.3, "length_m": 8, "width_m": 8}}],
        "commands": {"vx_mps": [0.3, 0.6], "frequency_hz": [2.5, 2.5], "swing_height_m": [0.1, 0.1],
                     "body_height_offset_m": [0, 0], "resample_interval_s": 1.0},
        "randomisation": {"friction": [0.6, 1.2], "motor_strength": [0.9, 1.1],
                          "push": {"interval_s": 0.5, "max_velocity_mps": 0.3}, "observation_noise": true},
        "student": {"action_scale": 1.5},
        "teacher": {"params": {"use_gait_command": true}}
      })"),
      "test.json");
  return c;
}

// An untrained student's package for `config`, written into this test's directory.
policies::neural::PolicySpec UntrainedStudent(const TrainingConfig& config, const robots::RobotModel& robot,
                                              const ActorCritic& model) {
  Rng rng(5);
  return WriteStudentPolicy(TestDir(), config, robot, model, model.Initialize(&rng), nlohmann::json::object());
}

TEST(TrainingEnvironmentTest, NetworkInputEqualsTheExportedPackagesOnTheSameStates) {
  const TrainingConfig config = SmallConfig();
  const robots::RobotModel robot = robots::LoadRobot("ask1");
  ActorCriticConfig small_actions;
  small_actions.actor_output_gain = 0.01f;  // near the default pose, so that the robot stands through the test
  const ActorCritic model{small_actions};
  Rng rng(5);
  const Eigen::VectorXf theta = model.Initialize(&rng);
  const std::string dir = TestDir();
  const policies::neural::PolicySpec spec = WriteStudentPolicy(dir, config, robot, model, theta, nlohmann::json::object());
  const TrainingResources resources = MakeTrainingResources(config, robot, spec, LOCOBENCH_SOURCE_DIR);
  TrainingEnvironment env(resources);
  const std::uint64_t seed = 42;
  env.BeginEpisode(seed, /*student_drives=*/true, /*teacher_labels=*/true);

  // Evaluation: the exported package through NeuralPolicy, on an engine at the package's own control period.
  auto policy = policies::neural::NeuralPolicy::Load(dir, robot);
  episodes::Episode eval(env.episode().setup(), episodes::ControlDecimation(*policy, 0.005, 4), policy->required_terms());
  policy->Reset(MixSeed(seed, HashName("episode.policy")));

  std::vector<float> actor(static_cast<size_t>(model.actor_input_size())),
      critic(static_cast<size_t>(model.critic_input_size())), velocity(3), label(12);
  int steps = 0, pushes_seen = 0;
  double last_speed = 0.0;
  while (!eval.done() && steps < 150) {
    env.Observe(actor.data(), critic.data(), velocity.data(), label.data());
    const policies::Action action = policy->Act(eval.observation());
    const std::vector<float>& expected = policy->last_network_input();
    ASSERT_EQ(expected.size(), actor.size());
    for (size_t i = 0; i < actor.size(); ++i) ASSERT_EQ(actor[i], expected[i]) << "input " << i << " at step " << steps;
    // The same state: the base position agrees bit for bit.
    ASSERT_EQ(env.episode().state().p_WB, eval.state().p_WB) << "step " << steps;
    (void)action;
    // Both driven by the same network output: the teacher's label (so that the robot walks through the test).
    std::vector<float> network(label.size());
    for (size_t k = 0; k < label.size(); ++k) network[k] = std::clamp(label[k], -1.0f, 1.0f);
    eval.Step(policies::neural::MapNetworkOutput(spec, resources.student_binding, network.data()));
    const StepOutcome outcome = env.Step(network.data());
    const double speed = eval.state().v_WB_W.head<2>().norm();
    if (std::abs(speed - last_speed) > 0.2) ++pushes_seen;
    last_speed = speed;
    ++steps;
    if (outcome.done) break;
  }
  EXPECT_GE(steps, 50) << eval.record().termination_detail << " / " << env.episode().record().termination_detail;
  EXPECT_GT(pushes_seen, 0);  // the comparison covered pushes too
}

// The command curriculum's range replaces the config's v_x range in every command of the episode.
TEST(TrainingEnvironmentTest, EpisodeCommandsComeFromTheGivenVxRange) {
  const TrainingConfig config = SmallConfig();
  const robots::RobotModel robot = robots::LoadRobot("ask1");
  const ActorCritic model{ActorCriticConfig{}};
  Rng rng(5);
  const std::string dir = TestDir();
  const policies::neural::PolicySpec spec =
      WriteStudentPolicy(dir, config, robot, model, model.Initialize(&rng), nlohmann::json::object());
  const TrainingResources resources = MakeTrainingResources(config, robot, spec, LOCOBENCH_SOURCE_DIR);
  TrainingEnvironment env(resources);
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    env.BeginEpisode(seed, true, false);
    ASSERT_EQ(env.episode().setup().commands.size(), 4u);  // 4 s, resampled every second
    for (const auto& segment : env.episode().setup().commands) {
      EXPECT_GE(segment.command.vx_mps, 0.3);
      EXPECT_LE(segment.command.vx_mps, 0.6);
    }
    env.BeginEpisode(seed, true, false, -1, Range{1.2, 1.4});
    for (const auto& segment : env.episode().setup().commands) {
      EXPECT_GE(segment.command.vx_mps, 1.2);
      EXPECT_LE(segment.command.vx_mps, 1.4);
    }
  }
}

// Walking off a tile ends the episode with the base short of half a tile from the spawn, because a front foot crosses
// the edge first. The outcome says it left the tile, and the curriculum promotes it: before, such a robot was held or
// demoted on every 8 x 8 m column.
TEST(TrainingEnvironmentTest, WalkingOffTheTileIsAPromotionThoughTheBaseIsShortOfHalfATile) {
  nlohmann::json doc = SmallConfig().source;
  doc["episode_length_s"] = 12;
  doc["terrains"] = {{{"terrain", {{"type", "random_uniform"}, {"difficulty", 0.0}, {"length_m", 4}, {"width_m", 4}}}}};
  doc["commands"]["vx_mps"] = {0.5, 0.5};
  doc["commands"]["resample_interval_s"] = 12.0;
  doc["randomisation"] = nlohmann::json::object();
  const TrainingConfig config = ParseTrainingConfig(doc, "off_the_tile.json");
  const robots::RobotModel robot = robots::LoadRobot("ask1");
  const ActorCritic model{ActorCriticConfig{}};
  const TrainingResources resources =
      MakeTrainingResources(config, robot, UntrainedStudent(config, robot, model), LOCOBENCH_SOURCE_DIR);
  TrainingEnvironment env(resources);
  env.BeginEpisode(2, /*student_drives=*/false, /*teacher_labels=*/true);  // builtin:trot walks it off
  std::vector<float> actor(static_cast<size_t>(model.actor_input_size())),
      critic(static_cast<size_t>(model.critic_input_size())), velocity(3), label(12), network(12, 0.0f);
  StepOutcome outcome;
  int steps = 0;
  for (; !outcome.done; ++steps) {
    env.Observe(actor.data(), critic.data(), velocity.data(), label.data());
    outcome = env.Step(network.data());
  }
  EXPECT_LT(steps, config.control_steps_per_episode());
  EXPECT_EQ(env.episode().record().termination, metrics::Termination::kLeftTerrain);
  EXPECT_TRUE(outcome.time_out);
  EXPECT_TRUE(outcome.distance.left_tile);
  EXPECT_DOUBLE_EQ(outcome.distance.tile_m, 4.0);
  EXPECT_LT(outcome.distance.walked_m, 2.0);  // the bug's condition: not past half a tile
  EXPECT_GT(outcome.distance.walked_m, 1.5);
  EXPECT_GT(0.5 * outcome.distance.commanded_m, outcome.distance.walked_m);
  CurriculumConfig curriculum;
  Rng level_rng(1);
  EXPECT_EQ(NextLevel(3, outcome.distance, curriculum, &level_rng), 4);
}

// The label of a control step is the mean of the teacher's labels at its four physics steps (DaggerConfig::
// label_mean): a replica episode stepped at the physics rate with the same held student action and a replica teacher
// gives the same mean; with label_mean off the label is the first physics step's.
TEST(TrainingEnvironmentTest, LabelIsTheMeanOfTheTeachersLabelsOverTheControlStep) {
  for (const bool label_mean : {true, false}) {
    TrainingConfig config = SmallConfig();
    config.dagger.label_mean = label_mean;
    const robots::RobotModel robot = robots::LoadRobot("ask1");
    const ActorCritic model{ActorCriticConfig{}};
    Rng rng(3);
    const std::string dir = TestDir() + (label_mean ? "/mean" : "/first");
    const policies::neural::PolicySpec spec =
        WriteStudentPolicy(dir, config, robot, model, model.Initialize(&rng), nlohmann::json::object());
    const TrainingResources resources = MakeTrainingResources(config, robot, spec, LOCOBENCH_SOURCE_DIR);
    TrainingEnvironment env(resources);
    const std::uint64_t seed = 7;
    env.BeginEpisode(seed, /*student_drives=*/true, /*teacher_labels=*/true);
    auto teacher = policies::builtin::MakeBuiltinPolicy(config.teacher.policy, robot, resources.teacher_params);
    teacher->Reset(MixSeed(seed, HashName("episode.policy")));
    episodes::Episode replica(env.episode().setup(), 1, env.episode().terms());
    ASSERT_EQ(config.decimation(), 4);

    std::vector<float> actor(static_cast<size_t>(model.actor_input_size())),
        critic(static_cast<size_t>(model.critic_input_size())), velocity(3), first(12), written(12);
    double largest_change = 0.0;
    for (int step = 0; step < 40 && !replica.done(); ++step) {
      env.Observe(actor.data(), critic.data(), velocity.data(), first.data());
      std::vector<float> network(first.size());
      for (size_t k = 0; k < first.size(); ++k) network[k] = std::clamp(first[k], -1.0f, 1.0f);
      const policies::Action student =
          policies::neural::MapNetworkOutput(spec, resources.student_binding, network.data());
      Eigen::VectorXd sum = Eigen::VectorXd::Zero(12);
      int count = 0;
      for (int substep = 0; substep < 4 && !replica.done(); ++substep) {
        const policies::Action a = teacher->Act(replica.observation());
        const Eigen::VectorXd label = TeacherLabel(a, replica.state(), spec, resources.student_binding);
        if (substep == 0) {
          for (int k = 0; k < 12; ++k) ASSERT_FLOAT_EQ(first[static_cast<size_t>(k)], static_cast<float>(label[k]));
        }
        sum += label;
        ++count;
        replica.Step(student);
      }
      written = first;
      const StepOutcome outcome = env.Step(network.data(), written.data());
      ASSERT_EQ(env.episode().state().p_WB, replica.state().p_WB) << "step " << step;
      for (int k = 0; k < 12; ++k) {
        const size_t i = static_cast<size_t>(k);
        const double expected = label_mean ? sum[k] / count : first[i];
        ASSERT_NEAR(written[i], expected, 1e-5) << "step " << step << " joint " << k;
        largest_change = std::max(largest_change, std::abs(sum[k] / count - first[i]));
      }
      if (outcome.done) break;
    }
    EXPECT_GT(largest_change, 1e-2);  // the teacher's targets change within a control step: the mean is not the first
  }
}

TEST(TrainingEnvironmentTest, TeacherLabelGivesTheTeachersTorqueUnderTheStudentsGains) {
  const TrainingConfig config = SmallConfig();
  const robots::RobotModel robot = robots::LoadRobot("ask1");
  const ActorCritic model{ActorCriticConfig{}};
  Rng rng(1);
  const std::string dir = TestDir();
  const policies::neural::PolicySpec spec = WriteStudentPolicy(dir, config, robot, model, model.Initialize(&rng), nlohmann::json::object());
  const policies::neural::PolicyBinding binding = policies::neural::BindPolicy(spec, robot);
  const int n = robot.nq();
  robots::RobotState state;
  state.q = Eigen::VectorXd::LinSpaced(n, -1.0, 1.0);
  state.qd = Eigen::VectorXd::LinSpaced(n, 3.0, -2.0);
  policies::Action teacher;
  teacher.q_target = Eigen::VectorXd::LinSpaced(n, 0.2, -0.4);
  teacher.kp = Eigen::VectorXd::Constant(n, 30.0);
  teacher.kd = Eigen::VectorXd::Constant(n, 0.8);
  teacher.tau_ff = Eigen::VectorXd::LinSpaced(n, -2.0, 5.0);
  const Eigen::VectorXd label = TeacherLabel(teacher, state, spec, binding);
  std::vector<float> output(label.data(), label.data() + label.size());
  // Unclipped labels: map them back with a clip wide enough (the package's clip is 100).
  const policies::Action student = policies::neural::MapNetworkOutput(spec, binding, output.data());
  for (int i = 0; i < n; ++i) {
    const double tau_teacher = teacher.kp[i] * (teacher.q_target[i] - state.q[i]) - teacher.kd[i] * state.qd[i] +
                               teacher.tau_ff[i];
    const double tau_student = student.kp[i] * (student.q_target[i] - state.q[i]) - student.kd[i] * state.qd[i];
    EXPECT_NEAR(tau_student, tau_teacher, 1e-4) << "joint " << i;
  }
  EXPECT_DOUBLE_EQ(student.kp[0], 20.0);
  EXPECT_DOUBLE_EQ(student.kd[0], 0.5);
}

// The swing clearance term reads each foot's height above the terrain under it and the episode's gait: recomputed
// from the engine's state with a clock of its own (the one start rule) and the terrain's heights, step for step.
TEST(TrainingEnvironmentTest, SwingClearanceTermMeasuresFeetAboveTheTerrainUnderThem) {
  nlohmann::json doc = SmallConfig().source;
  doc["reward_weights"] = {{"feet_clearance_cmd_linear", -30.0}};
  doc["commands"]["swing_height_m"] = {0.12, 0.12};
  const TrainingConfig config = ParseTrainingConfig(doc, "clearance.json");
  const robots::RobotModel robot = robots::LoadRobot("ask1");
  const ActorCritic model{ActorCriticConfig{}};
  const TrainingResources resources =
      MakeTrainingResources(config, robot, UntrainedStudent(config, robot, model), LOCOBENCH_SOURCE_DIR);
  EXPECT_NEAR(resources.foot_radius_m, 0.02, 0.01);
  TrainingEnvironment env(resources);
  env.BeginEpisode(3, /*student_drives=*/false, /*teacher_labels=*/true);
  const episodes::EpisodeSetup& setup = env.episode().setup();
  ASSERT_NE(setup.terrain, nullptr);
  const policies::GaitCommand& gait = setup.gait;
  EXPECT_DOUBLE_EQ(gait.swing_height_m, 0.12);
  policies::GaitClock clock;
  clock.Reset(gait.start_s, config.control_dt_s);
  const policies::GaitTiming timing{gait.frequency_hz, gait.phase_offsets, gait.stance_ratio, 0.07};

  std::vector<float> actor(static_cast<size_t>(model.actor_input_size())),
      critic(static_cast<size_t>(model.critic_input_size())), velocity(3), label(12), network(12, 0.0f);
  const size_t k = static_cast<size_t>(RewardTerm::kSwingFootClearance);
  int swinging_steps = 0, steps_where_world_z_differs = 0;
  for (int step = 0; step < 100; ++step) {
    env.Observe(actor.data(), critic.data(), velocity.data(), label.data());
    const StepOutcome outcome = env.Step(network.data());
    const auto& schedule = clock.Step(timing);
    FootArray phases{}, contact{}, above_terrain{}, world_z{};
    for (size_t f = 0; f < 4; ++f) {
      const Eigen::Vector3d& p_WF = env.episode().state().p_WF[f];
      phases[f] = schedule[f].phase;
      contact[f] = schedule[f].desired_contact;
      above_terrain[f] = p_WF.z() - setup.terrain->HeightAt(p_WF.x(), p_WF.y());
      world_z[f] = p_WF.z();
    }
    const double expected = SwingFootClearanceError(phases, gait.stance_ratio, contact, above_terrain,
                                                    gait.swing_height_m, resources.foot_radius_m);
    ASSERT_NEAR(outcome.reward.raw[k], expected, 1e-12) << "step " << step;
    ASSERT_NEAR(outcome.reward.raw[static_cast<size_t>(RewardTerm::kSwingFootClearanceShortfall)],
                SwingFootClearanceError(phases, gait.stance_ratio, contact, above_terrain, gait.swing_height_m,
                                        resources.foot_radius_m, ClearanceSides::kBelowOnly),
                1e-12)
        << "step " << step;
    EXPECT_NEAR(outcome.reward.weighted[k], -30.0 * config.control_dt_s * expected, 1e-12);
    if (expected > 1e-6) ++swinging_steps;
    const double with_world_z = SwingFootClearanceError(phases, gait.stance_ratio, contact, world_z,
                                                        gait.swing_height_m, resources.foot_radius_m);
    if (std::abs(with_world_z - expected) > 1e-6) ++steps_where_world_z_differs;
    if (outcome.done) break;
  }
  EXPECT_GT(swinging_steps, 30);
  EXPECT_GT(steps_where_world_z_differs, 30);  // the terrain is not at z 0: the heights are relative to it
}

TEST(TrainingEnvironmentTest, CriticInputIsThePapersLayout) {
  const TrainingConfig config = SmallConfig();
  const robots::RobotModel robot = robots::LoadRobot("ask1");
  const ActorCritic model{ActorCriticConfig{}};
  Rng rng(1);
  const policies::neural::PolicySpec spec =
      WriteStudentPolicy(TestDir(), config, robot, model, model.Initialize(&rng), nlohmann::json::object());
  // o^p 30 + command 3 + gait 12 + v_B 3 + foot forces 4 + friction, mass, strength 3 + 187 heights.
  EXPECT_EQ(CriticInputSize(spec), 242);
  EXPECT_EQ(spec.observation_size(), model.actor_input_size());
}

}  // namespace
}  // namespace locobench::train
