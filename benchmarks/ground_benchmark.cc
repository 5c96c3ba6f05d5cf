// What the ground costs: physics step rates and contact points per step of a standing and a trotting robot on flat,
// rough and stepped scenes, and the time to generate a terrain and build a World on it per tile size.
// Figures go in docs/performance.md and docs/terrains.md; nothing here is asserted.
#include <benchmark/benchmark.h>

#include <ctime>
#include <memory>
#include <nlohmann/json.hpp>

#include "benchmarks/benchmark_robots.h"
#include "benchmarks/ground_scenes.h"
#include "common/random.h"
#include "episodes/episode.h"
#include "policies/builtin/builtin_policy.h"
#include "sim/world.h"
#include "terrains/terrain_registry.h"

namespace {

using namespace locobench;

using benchmarks::Robot;

using benchmarks::MakeScene;
using benchmarks::Scene;
using benchmarks::Scenes;

// How a scene's ground reaches Bullet: as generated (exact geometry for stepped types: kExactGroundShape), as the
// sampled heightfield, or as the other exact candidate (boxes).
enum Ground { kAsGenerated = 0, kSampled = 1, kBoxes = 2 };
const char* kGroundNames[] = {"", "/heightfield", "/boxes"};

struct Setup {
  std::unique_ptr<terrains::Heightfield> terrain;
  sim::WorldConfig config;
  std::string label;
};

Setup MakeSetup(const robots::RobotModel& robot, int scene_index, int ground) {
  const Scene& scene = Scenes()[static_cast<size_t>(scene_index)];
  Setup setup;
  setup.terrain = MakeScene(scene, ground == kSampled);
  if (ground == kBoxes) setup.config.ground_shape = sim::GroundShape::kStepBoxes;
  setup.label = robot.name() + "/" + scene.name + kGroundNames[ground];
  return setup;
}

// Physics alone: the robot standing under PD at the default pose (across a riser on stepped scenes), warmed up 1 s.
void BM_Stand(benchmark::State& state) {
  const robots::RobotModel& robot = Robot(static_cast<int>(state.range(0)));
  const Setup setup = MakeSetup(robot, static_cast<int>(state.range(1)), static_cast<int>(state.range(2)));
  const terrains::Heightfield* terrain = setup.terrain.get();
  sim::World world(robot, terrain, setup.config);
  sim::InitialState initial;
  initial.p_WB.x() = Scenes()[static_cast<size_t>(state.range(1))].stand_x_m;
  initial.p_WB.z() = (terrain ? terrain->HeightAt(initial.p_WB.x(), 0) : 0.0) + robot.config().spawn_base_height_m;
  world.Reset(initial);
  const auto& c = robot.config();
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(robot.nq());
  for (int i = 0; i < 200; ++i) world.StepPd(c.default_q, 2.0 * c.kp, c.kd, zero);
  double contacts = 0.0;
  for (auto _ : state) {
    world.StepPd(c.default_q, 2.0 * c.kp, c.kd, zero);
    contacts += world.ground_contact_points();
  }
  state.counters["steps_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["contacts_per_step"] = contacts / static_cast<double>(state.iterations());
  state.counters["base_z_m"] = world.state().p_WB.z();
  state.SetLabel(setup.label);
}

episodes::EpisodeSetup TrotSetup(const robots::RobotModel& robot, const Setup& scene) {
  episodes::EpisodeSetup setup;
  setup.robot = &robot;
  setup.terrain = scene.terrain.get();
  setup.world = scene.config;
  setup.length_s = 10.0;
  setup.commands = {{0.0, {0.4, 0.0, 0.0}}};
  setup.init.random_yaw = false;
  return setup;
}

using benchmarks::Trot;

// The same gait on every scene: builtin:trot at 0.4 m/s along +x for 10 s from the spawn (stairs_straight climbs its
// first flight in that time), through the whole engine (episodes::RunEpisode: world, observation, policy, PD,
// terminations, recording).
void BM_Trot(benchmark::State& state) {
  const robots::RobotModel& robot = Robot(static_cast<int>(state.range(0)));
  const Setup scene = MakeSetup(robot, static_cast<int>(state.range(1)), static_cast<int>(state.range(2)));
  double simulated_s = 0.0;
  int ended_early = 0;
  for (auto _ : state) {
    const auto policy = Trot(robot);
    const episodes::EpisodeSetup setup = TrotSetup(robot, scene);
    const metrics::EpisodeRecord record = episodes::RunEpisode(setup, *policy);
    const double t_s = static_cast<double>(record.samples.size()) * record.control_dt_s;
    ended_early += t_s < setup.length_s - 1e-6;
    simulated_s += t_s;
  }
  state.counters["physics_steps_per_s"] = benchmark::Counter(simulated_s / 0.005, benchmark::Counter::kIsRate);
  state.counters["ended_early"] = ended_early;
  state.SetLabel(scene.label);
}

// The same trot with the engine's steps timed apart from the policy: an episodes::Episode stepped by hand, timing
// Episode::Step (the physics steps of one control step, and the engine's bookkeeping: observation, terminations,
// recording). Contacts per physics step over the whole trot (builtin:trot runs at the physics rate).
void BM_TrotPhysics(benchmark::State& state) {
  const robots::RobotModel& robot = Robot(static_cast<int>(state.range(0)));
  const Setup scene = MakeSetup(robot, static_cast<int>(state.range(1)), static_cast<int>(state.range(2)));
  double step_s = 0.0, contacts = 0.0, physics_steps = 0.0;
  for (auto _ : state) {
    const auto policy = Trot(robot);
    const episodes::EpisodeSetup setup = TrotSetup(robot, scene);
    const int decimation = episodes::ControlDecimation(*policy, setup.world.dt_s, setup.fallback_decimation);
    episodes::Episode episode(setup, decimation, policy->required_terms());
    policy->Reset(MixSeed(setup.seed, HashName("episode.policy")));  // as RunEpisode does
    while (!episode.done()) {
      const policies::Action action = policy->Act(episode.observation());
      const std::clock_t t0 = std::clock();
      episode.Step(action);
      step_s += static_cast<double>(std::clock() - t0) / CLOCKS_PER_SEC;
      contacts += episode.world().ground_contact_points() * decimation;  // the last physics step's, for each
      physics_steps += decimation;
    }
  }
  state.counters["step_us_per_physics_step"] = 1e6 * step_s / physics_steps;
  state.counters["contacts_per_step"] = contacts / physics_steps;
  state.SetLabel(scene.label);
}

// Terrain generation and World construction (ground shape + robot) for square tiles of range(0) metres; range(1) 1:
// the sampled heightfield of a stepped type.
void BM_Build(benchmark::State& state, terrains::TerrainSpec spec) {
  spec.length_m = spec.width_m = static_cast<double>(state.range(0));
  if (state.range(1) == 1) spec.ground = "heightfield";
  const robots::RobotModel& robot = Robot(0);
  // CPU time, not wall time: on a shared machine wall time mostly measures the neighbours.
  double generate_s = 0.0, world_s = 0.0;
  std::size_t samples = 0;
  for (auto _ : state) {
    const std::clock_t t0 = std::clock();
    const terrains::Heightfield hf = terrains::MakeTerrain(spec, 1);
    const std::clock_t t1 = std::clock();
    sim::World world(robot, &hf);
    const std::clock_t t2 = std::clock();
    benchmark::DoNotOptimize(world.state());
    generate_s += static_cast<double>(t1 - t0) / CLOCKS_PER_SEC;
    world_s += static_cast<double>(t2 - t1) / CLOCKS_PER_SEC;
    samples = hf.heights_m().size();
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["generate_ms"] = 1e3 * generate_s / n;
  state.counters["world_ms"] = 1e3 * world_s / n;
  state.counters["samples"] = static_cast<double>(samples);
  state.SetLabel(spec.type + (spec.ground.empty() ? "" : "/" + spec.ground));
}

// (robot, scene, ground): every scene as generated; stepped ones also sampled and as boxes.
void StandAndTrotArgs(benchmark::internal::Benchmark* b) {
  for (int robot = 0; robot < 2; ++robot)
    for (int scene = 0; scene < static_cast<int>(Scenes().size()); ++scene) {
      b->Args({robot, scene, kAsGenerated});
      const Scene& s = Scenes()[static_cast<size_t>(scene)];
      if (!s.plane && terrains::FindTerrainType(s.spec.type).stepped) {
        b->Args({robot, scene, kSampled});
        b->Args({robot, scene, kBoxes});
      }
    }
}

BENCHMARK(BM_Stand)->Apply(StandAndTrotArgs)->Unit(benchmark::kMicrosecond)->MinTime(0.5);
BENCHMARK(BM_Trot)->Apply(StandAndTrotArgs)->Unit(benchmark::kMillisecond)->Iterations(2);
BENCHMARK(BM_TrotPhysics)->Apply(StandAndTrotArgs)->Unit(benchmark::kMillisecond)->Iterations(2);
using benchmarks::Spec;
BENCHMARK_CAPTURE(BM_Build, pyramid_stairs_up, Spec("pyramid_stairs_up", 0.5))
    ->ArgsProduct({{8, 16, 24, 48}, {0, 1}})->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK_CAPTURE(BM_Build, stairs_straight, Spec("stairs_straight", 0.5))
    ->ArgsProduct({{24, 48}, {0, 1}})->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK_CAPTURE(BM_Build, discrete_obstacles, Spec("discrete_obstacles", 0.5))
    ->ArgsProduct({{8, 16, 48}, {0, 1}})->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK_CAPTURE(BM_Build, random_uniform, Spec("random_uniform", 0.3))
    ->ArgsProduct({{8, 16, 48}, {0}})->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
