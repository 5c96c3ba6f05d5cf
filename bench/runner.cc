#include "bench/runner.h"

#include <algorithm>
#include <atomic>
#include <map>
#include <mutex>
#include <numeric>
#include <thread>
#include <tuple>

#include "bench/command.h"
#include "common/error.h"
#include "common/json_fields.h"
#include "common/random.h"
#include "episodes/episode.h"
#include "metrics/metric_registry.h"
#include "policies/builtin/builtin_policy.h"
#include "policies/neural/policy_check.h"
#include "robots/robot_loader.h"

namespace locobench::bench {
namespace {

// Terrains shared by the episodes that walk on them: generated once, by the first worker that needs one (the others
// wait for it), and dropped when the last of its episodes has finished.
class TerrainCache {
 public:
  TerrainCache(const Suite& suite, const std::vector<EpisodeSpec>& episodes) : suite_(suite) {
    for (const EpisodeSpec& spec : episodes) {
      auto& entry = entries_[TerrainKeyOf(spec)];
      if (!entry) entry = std::make_shared<Entry>();
      ++entry->remaining;
    }
  }

  std::shared_ptr<const terrains::Heightfield> Acquire(const EpisodeSpec& spec) {
    std::shared_ptr<Entry> entry;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      entry = entries_.at(TerrainKeyOf(spec));
    }
    std::lock_guard<std::mutex> lock(entry->mutex);
    if (!entry->made) {
      entry->terrain = MakeEpisodeTerrain(suite_, spec);
      entry->made = true;
    }
    return entry->terrain;
  }

  void Release(const EpisodeSpec& spec) {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto it = entries_.find(TerrainKeyOf(spec));
    if (--it->second->remaining == 0) entries_.erase(it);
  }

 private:
  struct Entry {
    std::mutex mutex;
    bool made = false;
    std::shared_ptr<const terrains::Heightfield> terrain;  // nullptr: the flat plane
    size_t remaining = 0;                                  // episodes still to walk on it
  };
  const Suite& suite_;
  std::mutex mutex_;
  std::map<TerrainKey, std::shared_ptr<Entry>> entries_;
};

}  // namespace

reports::EpisodeRow EpisodeIdentity(const Suite& suite, const EpisodeSpec& spec) {
  reports::EpisodeRow row;
  row.id = spec.id;
  row.robot = suite.robot_labels[spec.robot];
  row.policy = suite.policies[spec.policy].label;
  row.terrain_type = suite.terrains[spec.terrain].label;
  row.difficulty = spec.difficulty;
  if (!IsPlainFlat(suite.terrains[spec.terrain])) {
    for (const auto& param : terrains::ResolveTerrain(EpisodeTerrainSpec(suite, spec)).params) {
      row.terrain_params.push_back(param);
    }
    // By name: the order results.json's readers (unordered objects) give back, so a redraw reproduces it.
    std::sort(row.terrain_params.begin(), row.terrain_params.end());
  }
  row.sweep = spec.sweep;
  row.command = {suite.commands[spec.command].name, ScaledSegments(spec.sweep, suite.commands[spec.command].segments)};
  row.seed = spec.seed;
  return row;
}

SuiteResources LoadSuiteResources(const Suite& suite) {
  SuiteResources resources;
  robots::LoadOptions options;
  options.load_visual_meshes = false;  // visuals are not simulated
  for (size_t r = 0; r < suite.robots.size(); ++r) {
    try {
      resources.robots.push_back(robots::LoadRobot(suite.robots[r], options));
    } catch (const InputError& error) {
      throw InputError(suite.file, IndexedPath("robots", r), error.what());
    }
  }
  const size_t num_robots = resources.robots.size();
  for (size_t p = 0; p < suite.policies.size(); ++p) {
    const PolicyRef& ref = suite.policies[p];
    auto& params = resources.builtin_params.emplace_back(num_robots, nlohmann::json::object());
    auto& errors = resources.policy_errors.emplace_back(num_robots);
    auto& package = resources.packages.emplace_back();
    std::string package_error;
    if (!ref.package_path.empty()) {
      try {
        package = policies::neural::LoadPolicyPackage(ref.package_path);
      } catch (const std::exception& error) {
        package_error = error.what();
      }
    }
    for (size_t r = 0; r < num_robots; ++r) {
      if (!ref.RunsOn(suite.robots[r])) continue;  // no episodes of this pair
      if (!package_error.empty()) {
        errors[r] = package_error;
        continue;
      }
      if (ref.package_path.empty()) {
        params[r] = policies::builtin::MergeBuiltinParams(
            ref.name, policies::builtin::LoadBuiltinParams(DataRoot(), resources.robots[r].name()), ref.params);
        if (!params[r].contains("source")) {
          resources.policy_warnings.push_back(
              ref.label + " on " + suite.robot_labels[r] + ": no tuning file (policies/builtin/params/" +
              resources.robots[r].name() + ".json): it runs on its default parameters, untuned for this robot");
        }
      }
      // A package runs on the robot it was trained for, unless the suite names the robot for it on purpose.
      if (package && package->spec.robot != resources.robots[r].name() && ref.robots.empty()) {
        throw InputError(suite.file, IndexedPath("policies", p),
                         ref.label + " was trained for " + package->spec.robot + ", not " + suite.robot_labels[r] +
                             ": a package runs on its own robot; to run it on " + suite.robot_labels[r] +
                             " as a deliberate transfer test, give its entry \"robots\": [\"" + suite.robot_labels[r] +
                             "\"]");
      }
      try {
        MakePolicy(suite, resources, p, r);  // binds it to the robot: joint names, gains, tuning fields
      } catch (const std::exception& error) {
        errors[r] = error.what();
        continue;
      }
      if (!package) continue;
      for (const auto& item : policies::neural::CheckPolicyAgainstRobot(*package, resources.robots[r]).items) {
        if (item.level != policies::neural::PolicyCheckItem::Level::kWarning) continue;
        resources.policy_warnings.push_back(ref.label + " on " + suite.robot_labels[r] + ": " + item.field + ": " +
                                            item.message);
      }
    }
    for (const std::string& outside : ref.outside_training) {
      resources.policy_warnings.push_back(ref.label + ": " + outside + " (policy.json training.command_ranges)");
    }
  }
  return resources;
}

std::unique_ptr<policies::Policy> MakePolicy(const Suite& suite, const SuiteResources& resources, size_t policy,
                                             size_t robot) {
  const PolicyRef& ref = suite.policies[policy];
  const robots::RobotModel& model = resources.robots[robot];
  if (ref.package_path.empty()) {
    return policies::builtin::MakeBuiltinPolicy(ref.name, model, resources.builtin_params[policy][robot],
                                                suite.world.gravity_mps2);
  }
  policies::neural::NeuralPolicyOptions options;
  options.observation_noise = suite.randomisation.observation_noise;
  return std::make_unique<policies::neural::NeuralPolicy>(resources.packages[policy], model, options);
}

std::unique_ptr<terrains::Heightfield> MakeEpisodeTerrain(const Suite& suite, const EpisodeSpec& spec) {
  const TerrainEntry& entry = suite.terrains[spec.terrain];
  if (IsPlainFlat(entry)) return nullptr;
  const terrains::TerrainSpec terrain = EpisodeTerrainSpec(suite, spec);
  // Seeded by the suite seed and the terrain alone: every robot and policy meets the same ground.
  const std::uint64_t seed = MixSeed(spec.seed, HashName("terrain." + terrain.type));
  return std::make_unique<terrains::Heightfield>(terrains::MakeTerrain(terrain, seed));
}

episodes::EpisodeSetup MakeEpisodeSetup(const Suite& suite, const EpisodeSpec& spec, const robots::RobotModel& robot,
                                        const terrains::Heightfield* terrain) {
  episodes::EpisodeSetup setup;
  setup.robot = &robot;
  setup.terrain = terrain;
  setup.world = suite.world;
  setup.fallback_decimation = suite.decimation;
  setup.length_s = suite.episode_length_s;
  setup.settle_window_s = suite.settle_window_s;
  setup.commands = suite.commands[spec.command].segments;
  setup.gait = suite.policies[spec.policy].gait.value_or(suite.gait);
  setup.init = suite.init;
  setup.randomisation = suite.randomisation;
  ApplySweepPoint(spec.sweep, &setup);
  // On directional tiles (a straight staircase) the robot starts facing the goal direction, +x, and success means
  // reaching the goal.
  const terrains::ResolvedTerrain resolved = terrains::ResolveTerrain(EpisodeTerrainSpec(suite, spec));
  if (resolved.goal_yaw_rad) {
    setup.init.random_yaw = false;
    setup.goal_yaw_rad = resolved.goal_yaw_rad;
    setup.goal_distance_m = resolved.goal_distance_m.value_or(0.0);
  }
  setup.seed = spec.episode_seed;
  return setup;
}

std::vector<reports::EpisodeRow> RunEpisodes(const Suite& suite, const SuiteResources& resources,
                                             const std::vector<EpisodeSpec>& episodes, const RunOptions& options) {
  std::vector<reports::EpisodeRow> rows(episodes.size());
  TerrainCache terrains(suite, episodes);
  // Taken grouped by terrain (stable within a group), so that a terrain's episodes run close together.
  std::vector<size_t> order(episodes.size());
  std::iota(order.begin(), order.end(), size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return TerrainKeyOf(episodes[a]) < TerrainKeyOf(episodes[b]); });
  std::atomic<size_t> next{0};
  std::mutex report_mutex;
  size_t done = 0;

  auto run_one = [&](size_t i) {
    const EpisodeSpec& spec = episodes[i];
    reports::EpisodeRow row = EpisodeIdentity(suite, spec);
    const robots::RobotModel& robot = resources.robots[spec.robot];
    std::unique_ptr<metrics::EpisodeRecord> record;
    std::shared_ptr<const terrains::Heightfield> terrain;
    try {
      const std::string& policy_error = resources.policy_errors[spec.policy][spec.robot];
      if (!policy_error.empty()) throw std::runtime_error("the policy cannot drive this robot: " + policy_error);
      const std::unique_ptr<policies::Policy> policy = MakePolicy(suite, resources, spec.policy, spec.robot);
      terrain = terrains.Acquire(spec);
      episodes::EpisodeSetup setup = MakeEpisodeSetup(suite, spec, robot, terrain.get());
      setup.check_pd_stability = true;
      setup.record_sole_ground = spec.keep_trace;
      record = std::make_unique<metrics::EpisodeRecord>(episodes::RunEpisode(setup, *policy));
      row.status = reports::StatusFromTermination(record->termination);
      row.message = record->termination_detail;
      if (record->pd_stability_ratio >= 1.0) {
        row.unstable_pd_gains_ratio = record->pd_stability_ratio;
        row.message = "unstable PD gains (" + FormatNumber(record->pd_stability_ratio) +
                      " × the explicit PD's stability limit at the physics step; robot inspect shows the margins)" +
                      (row.message.empty() ? "" : "; " + row.message);
      }
      row.metrics = metrics::ComputeEpisodeMetrics(*record);
    } catch (const std::exception& error) {
      row.status = reports::EpisodeStatus::kError;
      row.message = error.what();
    }
    if (record && options.on_record) options.on_record(spec, &row, *record, terrain.get());
    terrain.reset();
    terrains.Release(spec);
    std::lock_guard<std::mutex> lock(report_mutex);
    rows[i] = std::move(row);
    ++done;
    if (options.on_episode) options.on_episode(spec, rows[i], done, episodes.size());
  };

  // A failure outside an episode (the callback cannot write the results directory) stops every worker and is
  // rethrown once all have joined.
  std::exception_ptr failure;
  auto worker = [&] {
    for (size_t k = next++; k < episodes.size(); k = next++) {
      try {
        run_one(order[k]);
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
