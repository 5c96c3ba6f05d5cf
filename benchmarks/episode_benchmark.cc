// Where the time of an episode goes: raw physics (World::StepPd holding the default pose, no policy, no metrics) on
// the smoke suite's scenes, against the whole harness (RunEpisode with builtin:trot, plus metrics).
// Figures go in docs/performance.md; nothing here is asserted.
#include <benchmark/benchmark.h>

#include <chrono>
#include <memory>
#include <nlohmann/json.hpp>

#include "bench/episode.h"
#include "metrics/metric_registry.h"
#include "policies/builtin/builtin_policy.h"
#include "robots/robot_loader.h"
#include "sim/world.h"
#include "terrains/terrain_registry.h"

namespace {

using namespace locobench;

const robots::RobotModel& Robot(int index) {
  static const robots::RobotModel go1 = robots::LoadRobot("go1");
  static const robots::RobotModel ask1 = robots::LoadRobot("ask1");
  return index == 0 ? go1 : ask1;
}

// 0 flat (plane), 1 random_uniform d = 0.3, 2 stairs_straight 8 cm: the smoke suite's terrains.
std::unique_ptr<terrains::Heightfield> Scene(int index) {
  if (index == 0) return nullptr;
  terrains::TerrainSpec spec;
  spec.type = index == 1 ? "random_uniform" : "stairs_straight";
  spec.difficulty = 0.3;
  if (index == 2) spec.params["step_height_m"] = 0.08;
  return std::make_unique<terrains::Heightfield>(terrains::MakeTerrain(spec, 1));
}

const char* kScenes[] = {"flat", "random_uniform_0.3", "stairs_8cm"};

// Physics steps per second: the robot standing under PD at the default pose, warmed up 1 s first.
void BM_PhysicsStep(benchmark::State& state) {
  const robots::RobotModel& robot = Robot(static_cast<int>(state.range(0)));
  const auto terrain = Scene(static_cast<int>(state.range(1)));
  sim::World world(robot, terrain.get());
  sim::InitialState initial;
  initial.p_WB.z() = (terrain ? terrain->HeightAt(0, 0) : 0.0) + robot.config().spawn_base_height_m;
  world.Reset(initial);
  const auto& c = robot.config();
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(robot.nq());
  for (int i = 0; i < 200; ++i) world.StepPd(c.default_q, 2.0 * c.kp, c.kd, zero);
  for (auto _ : state) world.StepPd(c.default_q, 2.0 * c.kp, c.kd, zero);
  state.counters["steps_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["real_time_factor"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * world.config().dt_s, benchmark::Counter::kIsRate);
  state.SetLabel(robot.name() + "/" + kScenes[state.range(1)]);
}
BENCHMARK(BM_PhysicsStep)->ArgsProduct({{0, 1}, {0, 1, 2}})->Unit(benchmark::kMicrosecond);

// Wraps a policy and adds up the time its Act takes, so the episode's cost can be split into policy and the rest.
class TimedPolicy : public policies::Policy {
 public:
  explicit TimedPolicy(std::unique_ptr<policies::Policy> inner) : inner_(std::move(inner)) {}
  std::string name() const override { return inner_->name(); }
  std::vector<policies::ObservationTerm> required_terms() const override { return inner_->required_terms(); }
  double control_dt_s() const override { return inner_->control_dt_s(); }
  void Reset(std::uint64_t seed) override { inner_->Reset(seed); }
  policies::Action Act(const policies::Observation& observation) override {
    const auto start = std::chrono::steady_clock::now();
    policies::Action action = inner_->Act(observation);
    act_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return action;
  }
  double act_s = 0.0;

 private:
  std::unique_ptr<policies::Policy> inner_;
};

// One 10 s smoke episode through the harness: observation, builtin:trot, PD, terminations, recording, metrics.
// Counters split the wall time into the policy's Act, the metrics, and the rest (physics and the loop).
void BM_SmokeEpisode(benchmark::State& state) {
  const robots::RobotModel& robot = Robot(static_cast<int>(state.range(0)));
  const auto terrain = Scene(static_cast<int>(state.range(1)));
  const nlohmann::json params = policies::builtin::LoadBuiltinParams(LOCOBENCH_SOURCE_DIR, robot.name());
  double simulated_s = 0.0, act_s = 0.0, metrics_s = 0.0, total_s = 0.0;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    TimedPolicy policy(policies::builtin::MakeBuiltinPolicy("trot", robot, params));
    bench::EpisodeSetup setup;
    setup.robot = &robot;
    setup.terrain = terrain.get();
    setup.policy = &policy;
    setup.length_s = 10.0;
    setup.commands = {{0.0, {0.5, 0.0, 0.0}}};
    setup.init.random_yaw = state.range(1) != 2;
    const metrics::EpisodeRecord record = bench::RunEpisode(setup);
    const auto metrics_start = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(metrics::ComputeEpisodeMetrics(record));
    const auto end = std::chrono::steady_clock::now();
    metrics_s += std::chrono::duration<double>(end - metrics_start).count();
    total_s += std::chrono::duration<double>(end - start).count();
    act_s += policy.act_s;
    simulated_s += record.samples.size() * record.control_dt_s;
  }
  state.counters["policy_share"] = act_s / total_s;
  state.counters["metrics_share"] = metrics_s / total_s;
  state.counters["real_time_factor"] = benchmark::Counter(simulated_s, benchmark::Counter::kIsRate);
  state.counters["physics_steps_per_s"] = benchmark::Counter(simulated_s / 0.005, benchmark::Counter::kIsRate);
  state.SetLabel(robot.name() + "/" + kScenes[state.range(1)]);
}
BENCHMARK(BM_SmokeEpisode)->ArgsProduct({{0, 1}, {0, 1, 2}})->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
