// Collection cost of the trainer per control step (one training sample of one environment), to set beside the physics
// it contains (episode_benchmark's BM_PhysicsReplay) and the learning update (train_update_benchmark): the split of
// docs/training.md's "Throughput" (issue 11).
//  - EnvironmentStep/robot/terrain/teacher: TrainingEnvironment::Observe + Step for 1000 control steps (a 20 s
//    episode at 50 Hz, 4 physics steps each), commands 0.3–0.6 m/s. teacher 0: PPO's collection without its
//    sampling noise: the shipped policies/<robot>-seed actor drives, its forward pass for one environment included
//    (the trainer batches it over the environments: PpoAct); teacher 1: DAgger's, the teacher labelling every step
//    and its label driving, no network. items/s = control steps per second.
// Nothing here asserts a time.
#include <benchmark/benchmark.h>

#include <unistd.h>
#include <algorithm>
#include <filesystem>
#include <memory>

#include "common/random.h"
#include "policies/neural/ask1_actor.h"
#include "policies/neural/onnx_model.h"
#include "robots/robot_loader.h"
#include "train/actor_critic.h"
#include "train/ppo.h"
#include "train/student_policy.h"
#include "train/training_config.h"
#include "train/training_environment.h"

namespace {

using namespace locobench;
using namespace locobench::train;

constexpr const char* kRobots[] = {"go1", "ask1"};
constexpr const char* kTerrains[] = {R"({"type": "flat"})",
                                     R"({"type": "random_uniform", "difficulty": 0.3, "length_m": 32, "width_m": 32})"};

// Everything an environment shares, built once per (robot, terrain).
struct Shared {
  TrainingConfig config;
  robots::RobotModel robot;
  TrainingResources resources;
  ActorCritic model{ActorCriticConfig{}};
  TrainingState state;  // theta: the shipped package's actor
};

std::unique_ptr<Shared> MakeShared(int robot, int terrain) {
  const std::string json = std::string(R"({"name": "collect-benchmark", "robot": ")") + kRobots[robot] +
                           R"(", "environments": 1, "terrains": [{"terrain": )" + kTerrains[terrain] + R"(}],
      "commands": {"vx_mps": [0.3, 0.6], "vy_mps": [0, 0], "yaw_rate_radps": [0, 0], "frequency_hz": [2.5, 2.5],
                   "swing_height_m": [0.1, 0.1], "body_height_offset_m": [0, 0]},
      "randomisation": {"friction": [0.5, 1.25], "observation_noise": true},
      "student": {"action_scale": 1.5}, "teacher": {"params": {"use_gait_command": true}}})";
  auto shared = std::unique_ptr<Shared>(new Shared{
      ParseTrainingConfig(nlohmann::json::parse(json), "benchmark.json"), robots::LoadRobot(kRobots[robot]), {}});
  const ActorCritic& model = shared->model;
  Rng rng(1);
  const std::string dir = (std::filesystem::temp_directory_path() /
                           ("locobench_collect_benchmark_" + std::to_string(getpid()) + "_" + kRobots[robot]))
                              .string();
  const policies::neural::PolicySpec spec =
      WriteStudentPolicy(dir, shared->config, shared->robot, model, model.Initialize(&rng), nlohmann::json::object());
  shared->resources = MakeTrainingResources(shared->config, shared->robot, spec, LOCOBENCH_SOURCE_DIR);
  std::filesystem::remove_all(dir);
  shared->state = MakeTrainingState(model, 1, 1e-3);
  const auto onnx = policies::neural::OnnxModel::Load(std::string(LOCOBENCH_SOURCE_DIR) + "/policies/" +
                                                      kRobots[robot] + "-seed/policy.onnx");
  model.SetFromAsk1ActorWeights(policies::neural::ReadAsk1ActorWeights(model.config().actor, *onnx),
                                &shared->state.theta);
  return shared;
}

void EnvironmentStep(benchmark::State& state) {
  const int robot = static_cast<int>(state.range(0)), terrain = static_cast<int>(state.range(1));
  const bool teacher = state.range(2) != 0;
  const std::unique_ptr<Shared> shared = MakeShared(robot, terrain);
  TrainingEnvironment env(shared->resources);
  const Ppo ppo(shared->model, PpoConfig{});
  Eigen::MatrixXf actor_obs(shared->model.actor_input_size(), 1);
  const int n = shared->resources.student_spec.num_joints();
  std::vector<float> actor(static_cast<size_t>(shared->resources.student_spec.observation_size())),
      critic(static_cast<size_t>(CriticInputSize(shared->resources.student_spec))), velocity(3),
      label(static_cast<size_t>(n)), output(static_cast<size_t>(n), 0.0f);
  std::int64_t steps = 0;
  std::uint64_t seed = 1;
  for (auto _ : state) {
    env.BeginEpisode(seed++, /*student_drives=*/!teacher, /*teacher_labels=*/teacher);
    for (int t = 0; t < 1000; ++t) {
      env.Observe(actor.data(), critic.data(), velocity.data(), label.data());
      if (teacher) {
        for (int k = 0; k < n; ++k)
          output[static_cast<size_t>(k)] = std::clamp(label[static_cast<size_t>(k)], -1.0f, 1.0f);
      } else {
        actor_obs.col(0) = Eigen::Map<const Eigen::VectorXf>(actor.data(), actor_obs.rows());
        const Eigen::MatrixXf action = ppo.MeanActions(shared->state.theta, actor_obs);
        for (int k = 0; k < n; ++k) output[static_cast<size_t>(k)] = action(k, 0);
      }
      ++steps;
      if (env.Step(output.data(), teacher ? label.data() : nullptr).done) break;
    }
  }
  state.SetItemsProcessed(steps);
  state.SetLabel(std::string(kRobots[robot]) + (terrain == 0 ? "/flat" : "/rough d0.3") +
                 (teacher ? "/teacher drives and labels" : "/shipped student drives"));
}
BENCHMARK(EnvironmentStep)
    ->ArgNames({"robot", "terrain", "teacher"})
    ->ArgsProduct({{0, 1}, {0, 1}, {0, 1}})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3)
    ->MeasureProcessCPUTime();

}  // namespace

BENCHMARK_MAIN();
