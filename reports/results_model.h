// The results.json model (schema_version 1; docs/results.md describes every field, docs/results-schema.json is its
// JSON Schema). Plain records, as google/benchmark's Run: writers and readers only format them (results_json.h).
//
// Layout: {schema_version, context, episodes, aggregates, thresholds}. The schema version is independent of the
// software version; readers ignore unknown fields.
#pragma once

#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "metrics/aggregate.h"
#include "metrics/episode_record.h"
#include "metrics/metric_value.h"
#include "metrics/threshold.h"

namespace locobench::reports {

inline constexpr int kResultsSchemaVersion = 1;

// Which part of a suite a sharded run (`locobench run --shard I/N`) holds: enough for `locobench merge` to check that
// shards belong together and to put their episodes back in the suite's order.
struct ShardInfo {
  int index = 1;                         // I, 1-based
  int count = 1;                         // N
  std::string suite_hash;                // of the resolved suite: shards of one suite share it
  std::uint64_t suite_episodes = 0;      // episodes of the whole suite
  std::vector<std::uint64_t> positions;  // this shard's episodes: their indices in the suite's expansion order
};

// One shard a merged results directory was made from.
struct MergedShard {
  int index = 1;
  std::string host;
  std::string created_utc;
  int jobs = 1;
};

// How the run was made: enough to reproduce it and to tell two runs apart.
struct Context {
  std::string locobench_version;  // project version (CMake)
  std::string git_commit;         // full SHA, "+dirty" appended for uncommitted changes; "" unknown
  std::string build_type;         // CMAKE_BUILD_TYPE
  std::string bullet_version;     // e.g. "3.24"
  std::string host;
  std::string cpu;                // model name and core count
  std::string created_utc;        // ISO 8601, e.g. "2026-12-13T13:40:00Z"
  int jobs = 1;                   // worker threads (does not change episodes)
  nlohmann::json suite = nlohmann::json::object();  // the suite as resolved (defaults filled in)
  nlohmann::json inputs = nlohmann::json::object();  // the files the run read, with SHA-256 (bench/provenance.h)
  std::vector<std::uint64_t> seeds;
  std::optional<ShardInfo> shard;        // set in a shard's results
  std::vector<MergedShard> merged_from;  // set in results merged from shards, in shard order
};

// left_terrain: the robot walked past the edge of its tile (the suite's tile was too small for the command): neither a
// fall nor a success; excluded from success rates like error.
enum class EpisodeStatus { kCompleted, kFell, kLeftTerrain, kDiverged, kError };
inline constexpr EpisodeStatus kEpisodeStatuses[] = {EpisodeStatus::kCompleted, EpisodeStatus::kFell,
                                                     EpisodeStatus::kLeftTerrain, EpisodeStatus::kDiverged,
                                                     EpisodeStatus::kError};
std::string_view ToString(EpisodeStatus status);  // "completed", "fell", "left_terrain", "diverged", "error"
std::optional<EpisodeStatus> ParseEpisodeStatus(std::string_view text);
// Whether the episode counts towards success rates (not error, not left_terrain).
bool IsScoredForSuccess(EpisodeStatus status);
// kNone → completed; a fall (metrics::IsFall) → fell; kLeftTerrain → left_terrain; kDiverged → diverged;
// kError → error.
EpisodeStatus StatusFromTermination(metrics::Termination termination);

// A terrain's physical parameters at one difficulty ({"step_height_m", 0.14}, ...), sorted by name
// (terrains::ResolveTerrain's): what a difficulty means in metres and slopes. Empty for the plain flat plane.
using TerrainParams = std::vector<std::pair<std::string, double>>;

// One point of a suite's sweep (docs/suites.md "sweeps"): the parameter set to one value for the episode, e.g.
// {"friction", 0.4} or {"step_height_m", 0.12}. An empty parameter: the episode is not part of a sweep.
struct SweepPoint {
  std::string parameter;
  double value = 0.0;
  bool empty() const { return parameter.empty(); }
  auto operator<=>(const SweepPoint&) const = default;
};

struct Command {
  std::string name;                      // the suite's name for the schedule ("forward_0.5")
  std::vector<CommandSegment> segments;  // in time order; the first starts at 0
};

struct EpisodeRow {
  std::string id;  // unique in the run, stable across runs of the same suite
  std::string robot;
  std::string policy;
  std::string terrain_type;
  double difficulty = 0.0;  // [0, 1]
  TerrainParams terrain_params;  // the terrain's parameters at this difficulty (and sweep point)
  SweepPoint sweep;
  Command command;  // as run: a command_scale sweep point has scaled its velocities
  std::uint64_t seed = 0;
  EpisodeStatus status = EpisodeStatus::kCompleted;
  std::string message;               // termination detail or error message; may be empty
  metrics::MetricMap metrics;        // name → value or (null + status)
  std::string trace;                 // trace CSV path relative to the results directory; "" if none kept
  // Set when the episode's PD gains were past the explicit PD's stability limit at the physics step (ratio ≥ 1,
  // sim/pd_stability.h): its fall or divergence is the robot's gains, not the policy.
  std::optional<double> unstable_pd_gains_ratio;
};

// The episode's outcome in words, status and success together: "completed, successful", "completed, not successful
// (progress 0.66)", "fell at 7.30 s: FL_thigh touched the ground", "left the terrain at …", "diverged …", "error: …".
std::string Outcome(const EpisodeRow& row);
// The outcome without its detail ("fell at 7.30 s"), for titles and lists.
std::string ShortOutcome(const EpisodeRow& row);

// Cell of the aggregate table: one robot × policy × terrain type × difficulty × sweep point × command name.
struct AggregateKey {
  std::string robot;
  std::string policy;
  std::string terrain_type;
  double difficulty = 0.0;
  SweepPoint sweep;
  std::string command;
  auto operator<=>(const AggregateKey&) const = default;
};

struct AggregateRow {
  AggregateKey key;
  TerrainParams terrain_params;  // of the cell's terrain at its difficulty (its episodes')
  int n_episodes = 0;
  std::map<std::string, int> status_counts;                 // "completed" → n, … (every status, zeros included)
  metrics::SuccessRate success_rate;                        // over episodes scored for success (IsScoredForSuccess)
  std::map<std::string, metrics::MetricSummary> metrics;    // name → n, mean, std, median, 95 % t-interval
  // Two or more episodes (seeds), none an error, with every metric identical, value for value: one trajectory
  // counted n times (no noise source differs between the seeds), so the cell's intervals mean nothing.
  bool identical_across_seeds = false;
};

// Per robot × policy × terrain type × command: where success falls through `level` as difficulty grows; in a suite
// with sweeps, per swept parameter (and difficulty) as that parameter's value grows instead.
// A swept terrain parameter (one that changes with difficulty along a curve) at the threshold and its interval ends:
// linear interpolation between the sweep points, exact for the linear difficulty maps of every shipped type.
struct SweptParamAtThreshold {
  std::string name;
  std::optional<double> value, lower, upper;
};

struct ThresholdRow {
  std::string robot;
  std::string policy;
  std::string terrain_type;
  std::string command;
  std::string axis = "difficulty";  // what the curve runs along: "difficulty", or a swept parameter ("friction")
  double at_difficulty = 0.0;       // a sweep curve's difficulty (unused on the difficulty axis)
  metrics::Threshold threshold;     // its difficulty, lower and upper are on the axis (the parameter's unit)
  std::vector<SweptParamAtThreshold> params;  // the threshold in physical units
};

struct Results {
  int schema_version = kResultsSchemaVersion;
  Context context;
  std::vector<EpisodeRow> episodes;
  std::vector<AggregateRow> aggregates;
  std::vector<ThresholdRow> thresholds;
};

}  // namespace locobench::reports
