// Where the time of an episode goes, on the smoke suite's scenes: the whole engine (world built once, observation,
// builtin:trot at its own 200 Hz, PD, terminations, recording, then the metrics) against the physics of the same
// motion alone (a bare World built and replaying the episode's recorded joint torques, which reproduces the trajectory
// bit for bit: tests/episodes/episode_test.cc). Figures go in docs/performance.md; nothing here is asserted.
#include <benchmark/benchmark.h>

#include <chrono>
#include <memory>
#include <nlohmann/json.hpp>

#include "benchmarks/benchmark_robots.h"
#include "common/random.h"
#include "episodes/episode.h"
#include "episodes/spawn.h"
#include "metrics/metric_registry.h"
#include "policies/builtin/builtin_policy.h"
#include "sim/world.h"
#include "terrains/terrain_registry.h"

namespace {

using namespace locobench;

using benchmarks::Robot;

// 0 flat (plane), 1 random_uniform d = 0.3, 2 stairs_straight 8 cm: the smoke suite's terrains.
std::unique_ptr<terrains::Heightfield> Scene(int index) {
  if (index == 0) return nullptr;
  terrains::TerrainSpec spec;
  spec.type = index == 1 ? "random_uniform" : "stairs_straight";
  spec.difficulty = 0.3;
  if (index == 1) spec.length_m = spec.width_m = 16.0;
  if (index == 2) spec.params["step_height_m"] = 0.08;
  return std::make_unique<terrains::Heightfield>(terrains::MakeTerrain(spec, 1));
}

const char* kScenes[] = {"flat", "random_uniform_0.3", "stairs_8cm"};

episodes::EpisodeSetup SmokeSetup(const robots::RobotModel& robot, const terrains::Heightfield* terrain, int scene) {
  episodes::EpisodeSetup setup;
  setup.robot = &robot;
  setup.terrain = terrain;
  setup.length_s = 10.0;
  setup.commands = {{0.0, {0.5, 0.0, 0.0}}};
  setup.init.random_yaw = scene != 2;
  setup.init.joint_noise_rad = 0.03;
  setup.seed = 7;
  return setup;
}

using benchmarks::Trot;

// One 10 s smoke episode through the engine, then its metrics. Counters: physics steps per second of wall time, the
// real-time factor, and the metrics' share.
void BM_Episode(benchmark::State& state) {
  const robots::RobotModel& robot = Robot(static_cast<int>(state.range(0)));
  const int scene = static_cast<int>(state.range(1));
  const auto terrain = Scene(scene);
  double simulated_s = 0.0, metrics_s = 0.0, total_s = 0.0;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    const auto policy = Trot(robot);
    const metrics::EpisodeRecord record = episodes::RunEpisode(SmokeSetup(robot, terrain.get(), scene), *policy);
    const auto metrics_start = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(metrics::ComputeEpisodeMetrics(record));
    const auto end = std::chrono::steady_clock::now();
    metrics_s += std::chrono::duration<double>(end - metrics_start).count();
    total_s += std::chrono::duration<double>(end - start).count();
    simulated_s += static_cast<double>(record.samples.size()) * record.control_dt_s;
  }
  state.counters["metrics_share"] = metrics_s / total_s;
  state.counters["real_time_factor"] = benchmark::Counter(simulated_s, benchmark::Counter::kIsRate);
  state.counters["physics_steps_per_s"] = benchmark::Counter(simulated_s / 0.005, benchmark::Counter::kIsRate);
  state.SetLabel(robot.name() + "/" + kScenes[scene]);
}
BENCHMARK(BM_Episode)->ArgsProduct({{0, 1}, {0, 1, 2}})->Unit(benchmark::kMillisecond)->Iterations(3);

// The same motion as physics alone: a bare World, built from the episode's initial state, stepping the torques the
// episode applied (builtin:trot runs at the physics rate, so each sample holds one physics step's torques).
void BM_PhysicsReplay(benchmark::State& state) {
  const robots::RobotModel& robot = Robot(static_cast<int>(state.range(0)));
  const int scene = static_cast<int>(state.range(1));
  const auto terrain = Scene(scene);
  const episodes::EpisodeSetup setup = SmokeSetup(robot, terrain.get(), scene);
  const auto policy = Trot(robot);
  const metrics::EpisodeRecord record = episodes::RunEpisode(setup, *policy);
  Rng rng(MixSeed(setup.seed, HashName("episode.initial_state")));
  const sim::InitialState initial =
      episodes::DrawInitialState(robot, terrain.get(), setup.spawn_xy_m, setup.init, &rng);
  double simulated_s = 0.0;
  for (auto _ : state) {
    sim::World world(robot, terrain.get(), setup.world, initial);
    for (const metrics::EpisodeSample& sample : record.samples) world.StepTorque(sample.state.tau);
    benchmark::DoNotOptimize(world.state().p_WB);
    simulated_s += static_cast<double>(record.samples.size()) * setup.world.dt_s;
  }
  state.counters["real_time_factor"] = benchmark::Counter(simulated_s, benchmark::Counter::kIsRate);
  state.counters["physics_steps_per_s"] = benchmark::Counter(simulated_s / 0.005, benchmark::Counter::kIsRate);
  state.SetLabel(robot.name() + "/" + kScenes[scene]);
}
BENCHMARK(BM_PhysicsReplay)->ArgsProduct({{0, 1}, {0, 1, 2}})->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
