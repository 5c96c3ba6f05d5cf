// locobench train's run: a resumed run equals the uninterrupted one bit for bit, the weights do not depend on the
// number of threads, every phase runs and exports a package NeuralPolicy loads, and bad configs are refused naming the
// field.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "common/error.h"
#include "policies/neural/ask1_actor.h"
#include "policies/neural/neural_policy.h"
#include "policies/neural/onnx_model.h"
#include "robots/robot_loader.h"
#include "tests/temp_dir.h"
#include "train/checkpoint.h"
#include "train/student_policy.h"
#include "train/trainer.h"
#include "train/training_config.h"

namespace locobench::train {
namespace {

namespace fs = std::filesystem;

std::string TestDir(const std::string& suffix) {
  return (locobench::testing::UniqueTempDir(::testing::UnitTest::GetInstance()->current_test_info()->name()) / suffix)
      .string();
}

nlohmann::json TinyConfigJson() {
  return nlohmann::json::parse(R"({
    "name": "tiny", "robot": "go1", "seed": 3, "environments": 3, "steps_per_environment": 12,
    "episode_length_s": 0.2,
    "terrains": [{"terrain": {"type": "flat"}, "weight": 1},
                 {"terrain": {"type": "random_uniform", "difficulty": 0.2, "length_m": 4, "width_m": 4}}],
    "commands": {"vx_mps": [0.2, 0.5], "frequency_hz": [2.5, 2.5], "swing_height_m": [0.1, 0.1],
                 "body_height_offset_m": [0, 0], "resample_interval_s": 0.1},
    "randomisation": {"friction": [0.7, 1.1], "observation_noise": true},
    "student": {"action_scale": 1.5, "initial_std": 0.2},
    "teacher": {"params": {"use_gait_command": true}},
    "dagger": {"iterations": 2, "ramp_iterations": 1, "student_probability_start": 0.5,
               "student_probability_end": 0.75, "regression": {"epochs": 2, "minibatches": 2}},
    "critic_fit": {"iterations": 1, "regression": {"epochs": 1, "minibatches": 2}},
    "ppo": {"epochs": 1, "minibatches": 2},
    "ppo_iterations": 2,
    "checkpoint_interval": 1
  })");
}

TrainerResult Train(const TrainingConfig& config, const std::string& out, int jobs, bool resume, int max_iterations) {
  static const robots::RobotModel robot = robots::LoadRobot("go1");
  TrainerOptions options;
  options.out_dir = out;
  options.data_root = LOCOBENCH_SOURCE_DIR;
  options.jobs = jobs;
  options.resume = resume;
  options.progress = false;
  options.max_iterations = max_iterations;
  return RunTraining(config, robot, options);
}

void ExpectSameState(const std::string& a_dir, const std::string& b_dir) {
  const Checkpoint a = ReadCheckpoint(a_dir + "/checkpoint.lbtrain");
  const Checkpoint b = ReadCheckpoint(b_dir + "/checkpoint.lbtrain");
  EXPECT_EQ(a.state.iteration, b.state.iteration);
  EXPECT_EQ(a.state.samples, b.state.samples);
  EXPECT_TRUE(a.state.theta == b.state.theta);
  EXPECT_TRUE(a.state.adam.m == b.state.adam.m);
  EXPECT_TRUE(a.state.adam.v == b.state.adam.v);
  EXPECT_EQ(a.state.adam.steps, b.state.adam.steps);
  EXPECT_EQ(a.state.learning_rate, b.state.learning_rate);
  EXPECT_EQ(a.state.rng.State(), b.state.rng.State());
  EXPECT_TRUE(a.state.actor_average == b.state.actor_average);
}

// The config is refused, naming what is wrong.
void ExpectRefused(const nlohmann::json& doc, const std::string& message) {
  try {
    ParseTrainingConfig(doc, "refused.json");
    ADD_FAILURE() << "accepted; expected: " << message;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
  }
}

TEST(TrainerTest, ResumedRunEqualsTheUninterruptedOneAndThreadsDoNotMatter) {
  const TrainingConfig config = ParseTrainingConfig(TinyConfigJson(), "tiny.json");
  const std::string whole = TestDir("whole"), split = TestDir("split"), threads = TestDir("threads");
  const TrainerResult r = Train(config, whole, 1, false, 0);
  EXPECT_TRUE(r.finished);
  EXPECT_EQ(r.iterations, 5);  // 2 DAgger + 1 critic fit + 2 PPO
  EXPECT_EQ(r.samples, 5 * 3 * 12);

  // Stopped after DAgger's first iteration, then after the critic fit, then resumed to the end.
  EXPECT_FALSE(Train(config, split, 1, false, 1).finished);
  EXPECT_FALSE(Train(config, split, 1, true, 2).finished);
  EXPECT_TRUE(Train(config, split, 1, true, 0).finished);
  ExpectSameState(whole, split);

  Train(config, threads, 2, false, 0);
  ExpectSameState(whole, threads);

  // One log line per iteration, the phases in order, and no line repeated by the resumes.
  std::ifstream log(split + "/train_log.jsonl");
  std::vector<std::string> phases;
  std::vector<double> student_probability;
  for (std::string line; std::getline(log, line);) {
    const nlohmann::json j = nlohmann::json::parse(line);
    phases.push_back(j.at("phase"));
    student_probability.push_back(j.at("student_probability"));
  }
  EXPECT_EQ(phases, (std::vector<std::string>{"dagger", "dagger", "critic_fit", "ppo", "ppo"}));
  // The DAgger ramp from student_probability_start to student_probability_end, then the student alone.
  EXPECT_EQ(student_probability, (std::vector<double>{0.5, 0.75, 1.0, 1.0, 1.0}));
  EXPECT_TRUE(fs::exists(split + "/learning_curves.png"));
  EXPECT_TRUE(fs::exists(split + "/policy-distilled/policy.onnx"));

  // The exported package loads and acts.
  const robots::RobotModel robot = robots::LoadRobot("go1");
  auto policy = policies::neural::NeuralPolicy::Load(whole + "/policy", robot);
  const nlohmann::json provenance = policies::neural::LoadPolicySpec(whole + "/policy/policy.json").provenance;
  EXPECT_EQ(provenance.at("iterations"), 5);
  EXPECT_EQ(provenance.at("samples"), 180);
  EXPECT_EQ(provenance.at("phase"), "final");
  // Its contract: the config's command ranges, and the gait at their middle.
  const policies::TrainingConditions training = policies::neural::LoadPolicySpec(whole + "/policy").training;
  EXPECT_EQ(training.command_ranges.at("vx_mps"), (std::array<double, 2>{config.commands.vx_mps.lo,
                                                                          config.commands.vx_mps.hi}));
  EXPECT_EQ(training.gait.at("frequency_hz"), 0.5 * (config.commands.frequency_hz.lo + config.commands.frequency_hz.hi));
}

TEST(TrainingConfigTest, PackageGaitOverridesTheMiddleOfTheRanges) {
  nlohmann::json doc = TinyConfigJson();
  doc["commands"]["frequency_hz"] = {2.5, 2.5};
  doc["commands"]["swing_height_m"] = {0.1, 0.25};
  doc["package_gait"] = {{"swing_height_m", 0.15}};
  const policies::TrainingConditions t = StudentTrainingConditions(ParseTrainingConfig(doc, "gait.json"));
  EXPECT_EQ(t.gait.at("frequency_hz"), 2.5);
  EXPECT_EQ(t.gait.at("swing_height_m"), 0.15);  // not the middle, 0.175
  EXPECT_EQ(t.gait.at("phase_offsets"), nlohmann::json({0.5, 0.0, 0.0}));  // its one gait, the trot
  EXPECT_EQ(t.command_ranges.at("swing_height_m"), (std::array<double, 2>{0.1, 0.25}));
  doc["package_gait"] = {{"swing_height_m", 2.0}};
  EXPECT_THROW(ParseTrainingConfig(doc, "gait.json"), InputError);  // a gait's own ranges
}

TEST(TrainerTest, DaggerAverageIsWhatTheStudentExportsResumesExactlyAndStartsTheCriticFit) {
  nlohmann::json doc = TinyConfigJson();
  doc["dagger"]["average_decay"] = 0.75;
  doc["ppo_iterations"] = 0;
  const TrainingConfig config = ParseTrainingConfig(doc, "average.json");
  const std::string whole = TestDir("whole"), split = TestDir("split");
  const auto checkpoint = [&](int iterations) {
    EXPECT_FALSE(Train(config, split, 1, iterations > 1, 1).finished);
    return ReadCheckpoint(split + "/checkpoint.lbtrain").state;
  };
  const TrainingState first = checkpoint(1), second = checkpoint(2);
  const Eigen::Index n = second.actor_average.size();
  ASSERT_GT(n, 0);
  ASSERT_LT(n, second.theta.size());
  // ā₂ = 0.75·ā₁ + 0.25·θ₂ over the actor group, and it is not the last update's parameters.
  const Eigen::VectorXf expected = 0.75f * first.actor_average + 0.25f * second.theta.head(n);
  EXPECT_LT((second.actor_average - expected).cwiseAbs().maxCoeff(), 1e-7f);
  EXPECT_GT((second.actor_average - second.theta.head(n)).cwiseAbs().maxCoeff(), 1e-4f);

  // The package written after DAgger holds the average, weight for weight.
  const policies::neural::Ask1ActorConfig actor;
  const auto weights_of = [&](const std::string& dir) {
    return policies::neural::ReadAsk1ActorWeights(actor, *policies::neural::OnnxModel::Load(dir + "/policy.onnx"));
  };
  const policies::neural::Ask1ActorWeights exported = weights_of(split + "/policy");
  ActorCriticConfig model_config;
  model_config.actor = actor;
  const ActorCritic model(model_config);
  Eigen::VectorXf theta = second.theta;
  model.SetFromAsk1ActorWeights(exported, &theta);
  ASSERT_EQ(model.critic_offset(), n);
  EXPECT_TRUE(theta.head(model.log_std_offset()) == second.actor_average.head(model.log_std_offset()));

  // The critic fit goes on from the average and drops it; the resumed run equals the uninterrupted one.
  EXPECT_TRUE(Train(config, split, 1, true, 0).finished);
  EXPECT_TRUE(Train(config, whole, 2, false, 0).finished);
  ExpectSameState(whole, split);
  const TrainingState last = ReadCheckpoint(split + "/checkpoint.lbtrain").state;
  EXPECT_EQ(last.actor_average.size(), 0);
  EXPECT_TRUE(last.theta.head(model.log_std_offset()) == second.actor_average.head(model.log_std_offset()));
  const policies::neural::Ask1ActorWeights distilled = weights_of(split + "/policy-distilled");
  for (size_t k = 0; k < exported.actor.size(); ++k) EXPECT_EQ(exported.actor[k].W, distilled.actor[k].W) << k;

  doc["dagger"]["average_decay"] = 1.0;  // an average that never moves
  ExpectRefused(doc, "dagger.average_decay");
}

TEST(TrainerTest, StartsFromAPackagesActorAndRefusesAnotherInterface) {
  const TrainingConfig first = ParseTrainingConfig(TinyConfigJson(), "tiny.json");
  const std::string trained = TestDir("trained"), tuned = TestDir("tuned"), other = TestDir("other");
  Train(first, trained, 1, false, 0);

  // Only a critic fit after the start: the exported actor is the package's, weight for weight.
  nlohmann::json doc = TinyConfigJson();
  doc["student"]["initial_policy"] = trained + "/policy";
  doc["dagger"]["iterations"] = 0;
  doc["ppo_iterations"] = 0;
  Train(ParseTrainingConfig(doc, "tuned.json"), tuned, 1, false, 0);
  const policies::neural::Ask1ActorConfig actor;
  const auto read = [&](const std::string& dir) {
    return policies::neural::ReadAsk1ActorWeights(actor, *policies::neural::OnnxModel::Load(dir + "/policy.onnx"));
  };
  const policies::neural::Ask1ActorWeights a = read(trained + "/policy"), b = read(tuned + "/policy");
  for (size_t k = 0; k < a.actor.size(); ++k) {
    EXPECT_EQ(a.actor[k].W, b.actor[k].W) << k;
    EXPECT_EQ(a.encoder[k].b, b.encoder[k].b) << k;
    EXPECT_EQ(a.estimator[k].W, b.estimator[k].W) << k;
  }
  const Checkpoint start = ReadCheckpoint(tuned + "/checkpoint.lbtrain");
  EXPECT_EQ(start.state.iteration, 1);

  doc["student"]["action_scale"] = 1.0;  // the package was trained with 1.5
  try {
    Train(ParseTrainingConfig(doc, "other.json"), other, 1, false, 0);
    FAIL() << "a package of another action interface must be refused";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("policy.json: action"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("student.initial_policy"), std::string::npos) << e.what();
  }
}

TEST(TrainerTest, CurriculumLevelsMoveAreCheckpointedAndResumeExactly) {
  nlohmann::json doc = TinyConfigJson();
  doc["terrains"] = nlohmann::json::parse(R"([
      {"terrain": {"type": "flat", "length_m": 4, "width_m": 4}, "weight": 1},
      {"terrain": {"type": "pyramid_stairs_up", "length_m": 4, "width_m": 4}, "weight": 2}])");
  doc["curriculum"] = {{"levels", 4}, {"initial_max_level", 2}};
  doc["environments"] = 6;
  doc["steps_per_environment"] = 30;  // episodes of 0.2 s end within an iteration, so levels move
  const TrainingConfig config = ParseTrainingConfig(doc, "curriculum.json");
  const std::string whole = TestDir("whole"), split = TestDir("split");
  Train(config, whole, 2, false, 0);
  EXPECT_FALSE(Train(config, split, 1, false, 2).finished);
  EXPECT_TRUE(Train(config, split, 1, true, 0).finished);
  ExpectSameState(whole, split);
  const auto levels = [](const std::string& dir) {
    return nlohmann::json::parse(ReadCheckpoint(dir + "/checkpoint.lbtrain").caller_state).at("terrain_levels");
  };
  EXPECT_EQ(levels(whole), levels(split));
  EXPECT_EQ(levels(whole).size(), 6u);

  std::ifstream log(whole + "/train_log.jsonl");
  int downs = 0;
  for (std::string line; std::getline(log, line);) {
    const nlohmann::json j = nlohmann::json::parse(line);
    ASSERT_TRUE(j.at("terrain_level").is_number()) << line;
    // Episodes of 0.2 s walk less than half of what they are asked (0.2–0.5 m/s): levels go down, and none can walk
    // the 2 m to go up.
    EXPECT_EQ(j.at("terrain_moves").at("up"), 0);
    downs += j.at("terrain_moves").at("down").get<int>();
    ASSERT_EQ(j.at("terrain_level_per_terrain").size(), 2u);
    for (const auto& level : j.at("terrain_level_per_terrain")) {
      EXPECT_GE(level.get<double>(), 0.0);
      EXPECT_LE(level.get<double>(), 3.0);
    }
  }
  EXPECT_GT(downs, 0) << "the levels never moved";

  // A difficulty under a curriculum is refused: the level sets it.
  doc["terrains"][1]["terrain"]["difficulty"] = 0.5;
  ExpectRefused(doc, "terrains[1].terrain.difficulty");
  doc["terrains"][1]["terrain"].erase("difficulty");
  doc["curriculum"]["initial_max_level"] = 4;
  ExpectRefused(doc, "curriculum.initial_max_level: must be below levels (4)");
  // Rollouts shorter than an episode never end one by time (every iteration starts new episodes): refused.
  doc["curriculum"]["initial_max_level"] = 2;
  doc["steps_per_environment"] = 5;
  ExpectRefused(doc, "steps_per_environment: must be at least one episode (10 control steps)");
}

TEST(TrainerTest, CommandCurriculumWidensVxIsCheckpointedAndCanBeTakenUpOnResume) {
  nlohmann::json doc = TinyConfigJson();
  // Any tracking widens: the range grows by 0.5 per iteration from [0.2, 0.5] to the limits.
  doc["command_curriculum"] = {{"vx_limits_mps", {-1.0, 1.5}}, {"step_mps", 0.5}, {"reward_fraction", 0.0}};
  const TrainingConfig config = ParseTrainingConfig(doc, "commands.json");
  const std::string whole = TestDir("whole"), split = TestDir("split");
  Train(config, whole, 1, false, 0);
  std::ifstream log(whole + "/train_log.jsonl");
  std::vector<nlohmann::json> ranges;
  for (std::string line; std::getline(log, line);) {
    const nlohmann::json j = nlohmann::json::parse(line);
    ranges.push_back(j.at("command_vx_mps"));
    EXPECT_GT(j.at("tracking_lin_vel_fraction").get<double>(), 0.0);
    EXPECT_LE(j.at("tracking_lin_vel_fraction").get<double>(), 1.0);
  }
  const nlohmann::json expected = nlohmann::json::parse("[[0.2,0.5],[-0.3,1.0],[-0.8,1.5],[-1.0,1.5],[-1.0,1.5]]");
  ASSERT_EQ(ranges.size(), expected.size());
  for (size_t i = 0; i < ranges.size(); ++i) {
    EXPECT_NEAR(ranges[i][0].get<double>(), expected[i][0].get<double>(), 1e-12) << "iteration " << i;
    EXPECT_NEAR(ranges[i][1].get<double>(), expected[i][1].get<double>(), 1e-12) << "iteration " << i;
  }

  // A run started without it takes it up on resume, from the config's range; the range is in the checkpoint.
  const TrainingConfig without = ParseTrainingConfig(TinyConfigJson(), "tiny.json");
  EXPECT_FALSE(Train(without, split, 1, false, 2).finished);
  EXPECT_TRUE(Train(config, split, 1, true, 0).finished);
  const nlohmann::json caller = nlohmann::json::parse(ReadCheckpoint(split + "/checkpoint.lbtrain").caller_state);
  EXPECT_EQ(caller.at("command_vx_mps"), nlohmann::json::parse("[-1.0, 1.5]"));

  doc["command_curriculum"]["vx_limits_mps"] = {0.3, 1.5};  // does not contain commands.vx_mps [0.2, 0.5]
  ExpectRefused(doc, "command_curriculum.vx_limits_mps: must contain commands.vx_mps");
}

TEST(TrainerTest, RefusesToOverwriteARunAndToResumeNothing) {
  const TrainingConfig config = ParseTrainingConfig(TinyConfigJson(), "tiny.json");
  const std::string out = TestDir("run");
  EXPECT_THROW(Train(config, out, 1, true, 1), InputError);
  Train(config, out, 1, false, 1);
  try {
    Train(config, out, 1, false, 1);
    FAIL() << "a second fresh run into the same directory must be refused";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--resume"), std::string::npos) << e.what();
  }
}

TEST(TrainingConfigTest, BadFieldsNameTheField) {
  struct Case {
    const char* patch;
    const char* message;
  };
  const Case cases[] = {
      {R"({"environmets": 4})", "environmets: unknown field"},
      {R"({"environments": 0})", "environments:"},
      {R"({"commands": {"vx_mps": [1.0, 0.5]}})", "commands.vx_mps: must be [min, max] with min ≤ max"},
      {R"({"student": {"action_scale": -1}})", "student.action_scale:"},
      {R"({"teacher": {"policy": "policies/playground-go1"}})", "teacher.policy: must be a built-in controller"},
      {R"({"terrains": []})", "terrains: must be a non-empty array"},
      {R"({"terrains": [{"terrain": {"type": "lava"}}]})", "terrains[0].terrain.type:"},
      {R"({"control_dt_s": 0.013})", "control_dt_s: must be a whole number of physics_dt_s"},
      {R"({"dagger": {"regression": {"epochs": 0}}})", "dagger.regression.epochs:"},
      {R"({"reward_weights": {"feet_clearance": -30}})",
       "reward_weights.feet_clearance: is not a reward term (the terms: tracking_lin_vel, tracking_ang_vel"},
      {R"({"reward_weights": {"torques": "a lot"}})", "reward_weights.torques: must be a number"},
  };
  for (const Case& c : cases) {
    nlohmann::json doc = TinyConfigJson();
    doc.merge_patch(nlohmann::json::parse(c.patch));
    try {
      ParseTrainingConfig(doc, "tiny.json");
      ADD_FAILURE() << c.patch << " was accepted";
    } catch (const InputError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(std::string("tiny.json: ") + c.message), std::string::npos) << c.patch << " → " << what;
    }
  }
}

TEST(TrainingConfigTest, RewardWeightsOverrideTheTableByName) {
  nlohmann::json doc = TinyConfigJson();
  doc["reward_weights"] = {{"feet_clearance_cmd_linear", -30.0}, {"torques", -2e-4}};
  const TrainingConfig c = ParseTrainingConfig(doc, "weights.json");
  const RewardWeights table;
  for (int k = 0; k < kNumRewardTerms; ++k) {
    const auto term = static_cast<RewardTerm>(k);
    const double expected = term == RewardTerm::kSwingFootClearance ? -30.0
                            : term == RewardTerm::kTorques          ? -2e-4
                                                                    : table.weight[static_cast<size_t>(k)];
    EXPECT_EQ(c.reward.weight[static_cast<size_t>(k)], expected) << RewardTermName(term);
  }
}

// Every config in train/configs parses with this build (a shipped run's config must stay runnable), and the
// swing-height runs' configs set the weights their runs used.
TEST(TrainingConfigTest, ShippedConfigsParse) {
  int parsed = 0;
  for (const auto& entry : std::filesystem::directory_iterator(std::string(LOCOBENCH_SOURCE_DIR) + "/train/configs")) {
    if (entry.path().extension() != ".json") continue;
    const TrainingConfig c = LoadTrainingConfig(entry.path().string());
    EXPECT_EQ(c.decimation(), 4) << entry.path();
    EXPECT_EQ(c.control_steps_per_episode(), 1000) << entry.path();  // 20 s at 50 Hz
    EXPECT_FALSE(c.terrains.empty()) << entry.path();
    ++parsed;
  }
  EXPECT_GE(parsed, 9);
  const TrainingConfig shortfall =
      LoadTrainingConfig(std::string(LOCOBENCH_SOURCE_DIR) + "/train/configs/ask1_seed_clearance_shortfall.json");
  EXPECT_EQ(shortfall.reward.weight[static_cast<size_t>(RewardTerm::kSwingFootClearanceShortfall)], -30.0);
  EXPECT_EQ(shortfall.reward.weight[static_cast<size_t>(RewardTerm::kSwingFootClearance)], 0.0);
}

}  // namespace
}  // namespace locobench::train
