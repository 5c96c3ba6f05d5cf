#include "bench/runner.h"

#include <atomic>
#include <mutex>
#include <thread>

#include "bench/command.h"
#include "common/error.h"
#include "metrics/metric_registry.h"
#include "policies/builtin/builtin_policy.h"
#include "policies/neural/neural_policy.h"
#include "robots/robot_loader.h"
#include "terrains/random.h"

namespace locobench::bench {
namespace {

std::unique_ptr<policies::Policy> MakePolicy(const Suite& suite, const PolicyRef& ref,
                                             const robots::RobotModel& robot) {
  if (ref.package_path.empty()) {
    nlohmann::json params = policies::builtin::LoadBuiltinParams(DataRoot(), robot.name());
    params.merge_patch(ref.params);
    return policies::builtin::MakeBuiltinPolicy(ref.name, robot, params);
  }
  policies::neural::NeuralPolicyOptions options;
  options.observation_noise = suite.randomisation.observation_noise;
  return policies::neural::NeuralPolicy::Load(ref.package_path, robot, options);
}

reports::Command ToReportCommand(const CommandSchedule& schedule) {
  reports::Command command;
  command.name = schedule.name;
  for (const CommandSegment& s : schedule.segments) {
    command.segments.push_back({s.start_s, s.command.vx_mps, s.command.vy_mps, s.command.yaw_rate_radps});
  }
  return command;
}

reports::EpisodeRow BaseRow(const Suite& suite, const EpisodeSpec& spec) {
  reports::EpisodeRow row;
  row.id = spec.id;
  row.robot = suite.robots[spec.robot];
  row.policy = suite.policies[spec.policy].label;
  row.terrain_type = suite.terrains[spec.terrain].label;
  row.difficulty = spec.difficulty;
  row.command = ToReportCommand(suite.commands[spec.command]);
  row.seed = spec.seed;
  return row;
}

// Everything an episode needs, its randomisation drawn from the episode's own stream.
EpisodeSetup MakeSetup(const Suite& suite, const EpisodeSpec& spec, const robots::RobotModel& robot,
                       const terrains::Heightfield* terrain, policies::Policy& policy) {
  EpisodeSetup setup;
  setup.robot = &robot;
  setup.terrain = terrain;
  setup.policy = &policy;
  setup.world = suite.world;
  // A policy runs at its own control period (a neural one at its package's, a built-in one at its control_rate_hz);
  // the suite's decimation is for policies that declare none.
  setup.decimation = ControlDecimation(policy, suite.world.dt_s, suite.decimation);
  setup.length_s = suite.episode_length_s;
  setup.settle_window_s = suite.settle_window_s;
  setup.commands = suite.commands[spec.command].segments;
  setup.gait = suite.gait;
  setup.init = suite.init;
  // On directional tiles (a straight staircase) the robot starts facing the goal direction, +x, and success means
  // reaching the goal.
  terrains::TerrainSpec terrain_spec = suite.terrains[spec.terrain].spec;
  terrain_spec.difficulty = spec.difficulty;
  const terrains::ResolvedTerrain resolved = terrains::ResolveTerrain(terrain_spec);
  if (resolved.goal_yaw_rad) {
    setup.init.random_yaw = false;
    setup.goal_yaw_rad = resolved.goal_yaw_rad;
    setup.goal_distance_m = resolved.goal_distance_m.value_or(0.0);
  }
  setup.seed = spec.episode_seed;
  const Randomisation& r = suite.randomisation;
  terrains::Rng rng(terrains::MixSeed(spec.episode_seed, terrains::HashName("episode.randomisation")));
  setup.world.friction = rng.Uniform(r.friction_min, r.friction_max);
  setup.world.added_base_mass_kg = rng.Uniform(r.added_base_mass_min_kg, r.added_base_mass_max_kg);
  setup.perturbations.motor_strength = rng.Uniform(r.motor_strength_min, r.motor_strength_max);
  setup.perturbations.push_interval_s = r.push_interval_s;
  setup.perturbations.push_max_velocity_mps = r.push_max_velocity_mps;
  return setup;
}

}  // namespace

SuiteResources LoadSuiteResources(const Suite& suite) {
  SuiteResources resources;
  robots::LoadOptions options;
  options.load_visual_meshes = false;  // visuals are not simulated
  for (const std::string& robot : suite.robots) resources.robots.push_back(robots::LoadRobot(robot, options));
  for (const PolicyRef& ref : suite.policies) {
    std::vector<std::string>& errors = resources.policy_errors.emplace_back();
    for (const robots::RobotModel& robot : resources.robots) {
      try {
        MakePolicy(suite, ref, robot);
        errors.emplace_back();
      } catch (const std::exception& error) {
        errors.emplace_back(error.what());
      }
    }
  }
  return resources;
}

std::unique_ptr<terrains::Heightfield> MakeEpisodeTerrain(const Suite& suite, const EpisodeSpec& spec) {
  const TerrainEntry& entry = suite.terrains[spec.terrain];
  if (IsPlainFlat(entry)) return nullptr;
  terrains::TerrainSpec terrain = entry.spec;
  terrain.difficulty = spec.difficulty;
  // Seeded by the suite seed and the terrain alone: every robot and policy meets the same ground.
  const std::uint64_t seed = terrains::MixSeed(spec.seed, terrains::HashName("terrain." + terrain.type));
  return std::make_unique<terrains::Heightfield>(terrains::MakeTerrain(terrain, seed));
}

std::vector<reports::EpisodeRow> RunEpisodes(const Suite& suite, const SuiteResources& resources,
                                             const std::vector<EpisodeSpec>& episodes, const RunOptions& options) {
  std::vector<reports::EpisodeRow> rows(episodes.size());
  std::atomic<size_t> next{0};
  std::mutex report_mutex;
  size_t done = 0;

  auto run_one = [&](size_t i) {
    const EpisodeSpec& spec = episodes[i];
    reports::EpisodeRow row = BaseRow(suite, spec);
    const robots::RobotModel& robot = resources.robots[spec.robot];
    std::unique_ptr<metrics::EpisodeRecord> record;
    try {
      const std::string& policy_error = resources.policy_errors[spec.policy][spec.robot];
      if (!policy_error.empty()) throw std::runtime_error("the policy cannot drive this robot: " + policy_error);
      std::unique_ptr<policies::Policy> policy = MakePolicy(suite, suite.policies[spec.policy], robot);
      const std::unique_ptr<terrains::Heightfield> terrain = MakeEpisodeTerrain(suite, spec);
      record = std::make_unique<metrics::EpisodeRecord>(
          RunEpisode(MakeSetup(suite, spec, robot, terrain.get(), *policy)));
      row.status = reports::StatusFromTermination(record->termination);
      row.message = record->termination_detail;
      row.metrics = metrics::ComputeEpisodeMetrics(*record);
    } catch (const std::exception& error) {
      row.status = reports::EpisodeStatus::kError;
      row.message = error.what();
    }
    if (record && options.on_record) options.on_record(spec, &row, *record);
    std::lock_guard<std::mutex> lock(report_mutex);
    rows[i] = std::move(row);
    ++done;
    if (options.on_episode) options.on_episode(spec, rows[i], done, episodes.size());
  };

  // A failure outside an episode (the callback cannot write the results directory) stops every worker and is
  // rethrown once all have joined.
  std::exception_ptr failure;
  auto worker = [&] {
    for (size_t i = next++; i < episodes.size(); i = next++) {
      try {
        run_one(i);
      } catch (...) {
        std::lock_guard<std::mutex> lock(report_mutex);
        if (!failure) failure = std::current_exception();
        next = episodes.size();
      }
    }
  };
  const int jobs = std::max(1, std::min<int>(options.jobs, static_cast<int>(episodes.size())));
  std::vector<std::thread> threads;
  for (int j = 1; j < jobs; ++j) threads.emplace_back(worker);
  worker();
  for (auto& thread : threads) thread.join();
  if (failure) std::rethrow_exception(failure);
  return rows;
}

}  // namespace locobench::bench
