// Suite files (suites/*.json, docs/suites.md): robots × policies × terrains (× difficulties) × commands × seeds, and the
// settings shared by every episode. ParseSuite checks everything up front and names the field of each error
// (`terrains[2].difficulties[1]: must be in [0, 1], got 1.5`); ExpandSuite lists the episodes in a fixed order.
#pragma once

#include <algorithm>

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include "bench/sweep.h"
#include "common/velocity_command.h"
#include "episodes/episode_setup.h"
#include "policies/training_conditions.h"
#include "reports/results_dir.h"
#include "terrains/terrain_registry.h"

namespace locobench::bench {

struct PolicyRef {
  std::string label;         // results name it so: "label" in the suite, else the name; unique in a suite
  std::string name;          // "builtin:trot", or the policy package's folder name
  std::string package_path;  // for neural policies: folder holding policy.json (empty for builtin)
  nlohmann::json params = nlohmann::json::object();  // builtin parameters (override the robot's tuning file)
  std::vector<std::string> robots;  // the suite robots it runs on, as the suite names them; empty: all of them
  // The gait command its episodes get instead of the suite's, field by field: the defaults, the package's training
  // gait (policy.json "training.gait"), the suite's "gait" fields, this entry's "gait" fields, each over the one
  // before. Unset (the suite's gait) for a policy with neither a package gait nor an entry gait.
  std::optional<policies::GaitCommand> gait;
  policies::TrainingConditions training;      // a package's (policy.json "training"); empty for built-ins
  std::vector<std::string> outside_training;  // its gait and commands outside training.command_ranges, in words
  bool RunsOn(const std::string& robot) const {
    return robots.empty() || std::find(robots.begin(), robots.end(), robot) != robots.end();
  }
};

struct TerrainEntry {
  std::string label;               // "name" in the suite, else the type: results group episodes by it
  terrains::TerrainSpec spec;      // difficulty unset here; one episode per entry of difficulties
  std::vector<double> difficulties;
};

struct CommandSchedule {
  std::string name;
  std::vector<CommandSegment> segments;  // first starts at 0
};

enum class TraceSelection { kNone, kFirstSeed, kAll };

struct Suite {
  std::string file;
  std::string name;
  std::string description;
  std::vector<std::string> robots;        // as the suite writes them: a shipped robot's name or a path
  std::vector<std::string> robot_labels;  // how ids and results name them: the name, or a path's robot folder or
                                          // URDF stem ("../corpus/a1/robot.json" → "a1"); unique in a suite
  std::vector<PolicyRef> policies;
  std::vector<TerrainEntry> terrains;
  std::vector<CommandSchedule> commands;
  std::vector<std::uint64_t> seeds;
  double episode_length_s = 20.0;
  double settle_window_s = 1.0;
  sim::WorldConfig world;
  int decimation = 4;  // physics steps per control step of policies that declare no control period
  episodes::InitialRandomisation init;
  episodes::Randomisation randomisation;
  policies::GaitCommand gait;
  std::vector<Sweep> sweeps;                           // each its own set of episodes (bench/sweep.h); empty: none
  TraceSelection traces = TraceSelection::kFirstSeed;  // kept episodes also get their plots
  reports::EpisodeArtifactOptions artifacts;           // "trace_rate_hz" and "plots": what a kept episode writes
  nlohmann::json resolved;  // the suite with defaults filled in, for results.json's context
};

// The flat type with nothing set directly is Bullet's exact ground plane (unbounded); everything else is a heightfield.
bool IsPlainFlat(const TerrainEntry& entry);

// Tiles are made large enough for the commands (ParseSuite): for each bounded, non-directional tile, the farthest any
// command takes the base from the spawn (Σ |v_xy| × duration, a straight-line bound) plus a body margin and the spawn
// noise must fit between the spawn and the nearest edge. A tile whose size the suite leaves to the type's default
// grows to fit; a size the suite sets that is too small is an error naming the field. Directional tiles
// (stairs_straight) are laid out along their goal. An episode that still walks off a tile ends as left_terrain.
// Distance [m] the farthest-reaching command can carry the base in one episode, and that command's name.
std::pair<double, std::string> CommandReach(const Suite& suite);

// One episode of a suite, before anything is loaded.
struct EpisodeSpec {
  std::string id;  // "go1/builtin:trot/stairs_straight@0.5/forward_0.4/seed3": unique, stable; a sweep point's
                   // episodes name it after the terrain: ".../stairs_straight@0/step_height_m=0.12/forward_0.4/seed3"
  size_t robot = 0, policy = 0, terrain = 0, command = 0;  // indices into the suite's lists
  double difficulty = 0.0;
  reports::SweepPoint sweep;     // empty outside sweeps
  std::uint64_t seed = 0;        // the suite's seed value
  std::uint64_t episode_seed = 0;  // seeds the episode's generators: the same for every robot and policy
  bool keep_trace = false;
};

// Reads and checks a suite file. Throws InputError(file, field path, message).
Suite LoadSuite(const std::string& path);
Suite ParseSuite(const nlohmann::json& doc, const std::string& file);

// robots × policies × terrains × difficulties × (no sweep point, or each point of each sweep) × commands × seeds,
// in that nesting order.
std::vector<EpisodeSpec> ExpandSuite(const Suite& suite);

// The terrain an episode walks on: its entry's spec at the episode's difficulty, with a terrain sweep point applied.
terrains::TerrainSpec EpisodeTerrainSpec(const Suite& suite, const EpisodeSpec& episode);
// What picks an episode's ground: every robot, policy and command with one key walks on the same terrain (the sweep
// point only when it is a terrain parameter).
using TerrainKey = std::tuple<size_t, double, reports::SweepPoint, std::uint64_t>;
TerrainKey TerrainKeyOf(const EpisodeSpec& episode);

}  // namespace locobench::bench
