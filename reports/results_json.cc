#include "reports/results_json.h"

#include <cmath>
#include <limits>
#include <set>

#include "common/error.h"
#include "common/input_file.h"
#include "common/json_fields.h"
#include "common/output_file.h"
#include "metrics/metric_registry.h"
#include "reports/leaderboard.h"

namespace locobench::reports {
namespace {

using json = nlohmann::json;
using ojson = nlohmann::ordered_json;

// ---- writing ----

ojson Num(double v) { return std::isfinite(v) ? ojson(v) : ojson(nullptr); }
ojson Num(const std::optional<double>& v) { return v ? Num(*v) : ojson(nullptr); }

ojson ContextToJson(const Context& c) {
  ojson j;
  j["locobench_version"] = c.locobench_version;
  j["git_commit"] = c.git_commit;
  j["build_type"] = c.build_type;
  j["bullet_version"] = c.bullet_version;
  j["host"] = c.host;
  j["cpu"] = c.cpu;
  j["created_utc"] = c.created_utc;
  j["jobs"] = c.jobs;
  j["statistics"] = {{"metric_interval", "student_t_95_mean"}, {"success_interval", "wilson_95"}};
  // The suite arrives as a sorted nlohmann::json; re-parsing keeps its (sorted) order and makes it ordered_json.
  j["suite"] = ojson::parse(c.suite.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace));
  j["seeds"] = c.seeds;
  if (!c.inputs.empty())
    j["inputs"] = ojson::parse(c.inputs.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace));
  if (c.shard) {
    j["shard"] = {{"index", c.shard->index},
                  {"count", c.shard->count},
                  {"suite_hash", c.shard->suite_hash},
                  {"suite_episodes", c.shard->suite_episodes},
                  {"positions", c.shard->positions}};
  }
  if (!c.merged_from.empty()) {
    j["merged_from"] = ojson::array();
    for (const MergedShard& m : c.merged_from) {
      j["merged_from"].push_back(
          {{"index", m.index}, {"host", m.host}, {"created_utc", m.created_utc}, {"jobs", m.jobs}});
    }
  }
  return j;
}

ojson CommandToJson(const Command& c) {
  ojson j;
  j["name"] = c.name;
  j["segments"] = ojson::array();
  for (const CommandSegment& s : c.segments) {
    j["segments"].push_back(
        {{"start_s", Num(s.start_s)}, {"vx_mps", Num(s.command.vx_mps)}, {"vy_mps", Num(s.command.vy_mps)},
         {"yaw_rate_radps", Num(s.command.yaw_rate_radps)}});
  }
  return j;
}

ojson ParamsToJson(const TerrainParams& params) {
  ojson j = ojson::object();
  for (const auto& [name, value] : params) j[name] = Num(value);
  return j;
}

ojson SweepToJson(const SweepPoint& sweep) { return {{"parameter", sweep.parameter}, {"value", Num(sweep.value)}}; }

ojson EpisodeToJson(const EpisodeRow& e) {
  ojson j;
  j["id"] = e.id;
  j["robot"] = e.robot;
  j["policy"] = e.policy;
  j["terrain_type"] = e.terrain_type;
  j["difficulty"] = Num(e.difficulty);
  if (!e.terrain_params.empty()) j["terrain_params"] = ParamsToJson(e.terrain_params);
  if (!e.sweep.empty()) j["sweep"] = SweepToJson(e.sweep);
  j["command"] = CommandToJson(e.command);
  j["seed"] = e.seed;
  j["status"] = std::string(ToString(e.status));
  j["message"] = e.message;
  ojson m = ojson::object(), why = ojson::object();
  for (const auto& [name, v] : e.metrics) {
    m[name] = Num(v.value);
    if (!v.value || !std::isfinite(*v.value)) why[name] = v.status.empty() ? "non-finite result" : v.status;
  }
  j["metrics"] = std::move(m);
  j["metric_status"] = std::move(why);
  if (!e.trace.empty()) j["trace"] = e.trace;
  if (e.unstable_pd_gains_ratio) j["unstable_pd_gains_ratio"] = Num(e.unstable_pd_gains_ratio);
  return j;
}

ojson SummaryToJson(const metrics::MetricSummary& s) {
  return {{"n", s.n},           {"n_missing", s.n_missing}, {"mean", Num(s.mean)},      {"std", Num(s.std)},
          {"median", Num(s.median)}, {"ci_low", Num(s.ci_low)}, {"ci_high", Num(s.ci_high)}};
}

ojson SuccessRateToJson(const metrics::SuccessRate& r) {
  return {
      {"successes", r.successes}, {"n", r.n}, {"value", Num(r.rate)}, {"lower", Num(r.lower)}, {"upper", Num(r.upper)}};
}

ojson AggregateToJson(const AggregateRow& a) {
  ojson j;
  j["robot"] = a.key.robot;
  j["policy"] = a.key.policy;
  j["terrain_type"] = a.key.terrain_type;
  j["difficulty"] = Num(a.key.difficulty);
  if (!a.terrain_params.empty()) j["terrain_params"] = ParamsToJson(a.terrain_params);
  if (!a.key.sweep.empty()) j["sweep"] = SweepToJson(a.key.sweep);
  j["command"] = a.key.command;
  j["n_episodes"] = a.n_episodes;
  if (a.identical_across_seeds) j["identical_across_seeds"] = true;
  j["status_counts"] = ojson::object();
  for (const auto& [status, n] : a.status_counts) j["status_counts"][status] = n;
  j["success_rate"] = SuccessRateToJson(a.success_rate);
  j["metrics"] = ojson::object();
  for (const auto& [name, s] : a.metrics) j["metrics"][name] = SummaryToJson(s);
  return j;
}

ojson ThresholdToJson(const ThresholdRow& t) {
  ojson j;
  j["robot"] = t.robot;
  j["policy"] = t.policy;
  j["terrain_type"] = t.terrain_type;
  j["command"] = t.command;
  j["metric"] = "success_rate";
  // A sweep curve names its axis and difficulty, and its crossing is a value of the parameter, not a difficulty.
  const bool sweep = t.axis != "difficulty";
  if (sweep) {
    j["axis"] = t.axis;
    j["at_difficulty"] = Num(t.at_difficulty);
  }
  j["level"] = Num(t.threshold.level);
  j["status"] = metrics::ToString(t.threshold.status);
  j[sweep ? "value" : "difficulty"] = Num(t.threshold.difficulty);
  j["lower"] = Num(t.threshold.lower);
  j["upper"] = Num(t.threshold.upper);
  if (!t.params.empty()) {
    j["params"] = ojson::object();
    for (const SweptParamAtThreshold& p : t.params) {
      j["params"][p.name] = {{"value", Num(p.value)}, {"lower", Num(p.lower)}, {"upper", Num(p.upper)}};
    }
  }
  return j;
}

ojson LeaderboardCellToJson(const LeaderboardCell& c) {
  ojson j;
  j["terrain_type"] = c.terrain;
  j["n_episodes"] = c.n_episodes;
  j["falls"] = c.falls;
  j["success_rate"] = SuccessRateToJson(c.success);
  j["difficulties"] = ojson::array();
  for (const double d : c.difficulties) j["difficulties"].push_back(Num(d));
  j["params_at_easiest"] = ParamsToJson(c.params_at_easiest);
  j["params_at_hardest"] = ParamsToJson(c.params_at_hardest);
  j["thresholds"] = ojson::array();
  for (const LeaderboardThreshold& t : c.thresholds) {
    ojson tj = {{"level", Num(t.threshold.level)},           {"status", metrics::ToString(t.threshold.status)},
                {"difficulty", Num(t.threshold.difficulty)}, {"lower", Num(t.threshold.lower)},
                {"upper", Num(t.threshold.upper)},           {"params", ojson::object()}};
    for (const SweptParamAtThreshold& p : t.params) {
      tj["params"][p.name] = {{"value", Num(p.value)}, {"lower", Num(p.lower)}, {"upper", Num(p.upper)}};
    }
    j["thresholds"].push_back(std::move(tj));
  }
  return j;
}

ojson LeaderboardToJson(const Leaderboard& board) {
  ojson rows = ojson::array();
  for (const LeaderboardRow& r : board.rows) {
    ojson j;
    j["robot"] = r.robot;
    j["policy"] = r.policy;
    if (!r.variant.empty()) j["sweep"] = SweepToJson(r.variant);
    if (r.flat_tracking) j["flat_lin_vel_error_mps"] = SummaryToJson(*r.flat_tracking);
    j["cells"] = ojson::array();
    for (const LeaderboardCell& c : r.cells) j["cells"].push_back(LeaderboardCellToJson(c));
    rows.push_back(std::move(j));
  }
  return rows;
}

// ---- reading ----
// results.json is written by locobench: unknown fields are ignored (a newer writer's additions), everything read is
// type-checked with its field path in the error (common/json_fields.h).

std::string OptString(const JsonFields& f, const std::string& key) {
  const auto v = f.Optional(key);
  return v ? v->String() : std::string();
}

std::optional<double> OptNumberOrNull(const JsonFields& f, const std::string& key) {
  const auto v = f.Optional(key);
  return v ? v->NumberOrNull() : std::nullopt;
}

int Int(const JsonValue& v) { return static_cast<int>(v.Integer(Range{INT32_MIN, INT32_MAX})); }
// A count: 0 … 2^31 − 1 (docs/results-schema.json's minimum).
int Count(const JsonValue& v, double minimum = 0.0) { return static_cast<int>(v.Integer(Range{minimum, INT32_MAX})); }
// A rate or interval end: null, or in [0, 1].
std::optional<double> Fraction(const JsonValue& v) {
  const std::optional<double> x = v.NumberOrNull();
  if (x && !(*x >= 0.0 && *x <= 1.0)) v.Fail("must be in [0, 1], got " + FormatNumber(*x));
  return x;
}

// The metrics' documented ranges (metrics.md): a value outside its metric's range cannot have been measured.
const metrics::MetricRegistry& Registry() {
  static const metrics::MetricRegistry registry = metrics::MakeDefaultMetricRegistry();
  return registry;
}

JsonFields Object(const JsonValue& v) { return JsonFields(v.json(), v.file(), v.path()); }

Context ReadContext(const JsonValue& value) {
  const JsonFields f = Object(value);
  Context c;
  c.locobench_version = OptString(f, "locobench_version");
  c.git_commit = OptString(f, "git_commit");
  c.build_type = OptString(f, "build_type");
  c.bullet_version = OptString(f, "bullet_version");
  c.host = OptString(f, "host");
  c.cpu = OptString(f, "cpu");
  c.created_utc = OptString(f, "created_utc");
  if (const auto v = f.Optional("jobs")) c.jobs = Int(*v);
  if (const auto v = f.Optional("suite")) c.suite = Object(*v).object();
  if (const auto v = f.Optional("inputs")) c.inputs = Object(*v).object();
  if (const auto v = f.Optional("seeds")) {
    for (size_t i = 0; i < v->ArraySize(); ++i) c.seeds.push_back(v->Element(i).Unsigned());
  }
  if (const auto v = f.Optional("shard")) {
    const JsonFields s = Object(*v);
    ShardInfo& shard = c.shard.emplace();
    shard.index = Int(s.Required("index"));
    shard.count = Int(s.Required("count"));
    shard.suite_hash = s.Required("suite_hash").String();
    shard.suite_episodes = s.Required("suite_episodes").Unsigned();
    const JsonValue positions = s.Required("positions");
    for (size_t i = 0; i < positions.ArraySize(); ++i) shard.positions.push_back(positions.Element(i).Unsigned());
  }
  if (const auto v = f.Optional("merged_from")) {
    for (size_t i = 0; i < v->ArraySize(); ++i) {
      const JsonFields m = Object(v->Element(i));
      c.merged_from.push_back({Int(m.Required("index")), OptString(m, "host"), OptString(m, "created_utc"),
                               m.Optional("jobs") ? Int(*m.Optional("jobs")) : 1});
    }
  }
  return c;
}

Command ReadCommand(const JsonValue& value) {
  const JsonFields f = Object(value);
  Command c;
  c.name = f.Required("name").String();
  if (const auto v = f.Optional("segments")) {
    for (size_t i = 0; i < v->ArraySize(); ++i) {
      const JsonFields s = Object(v->Element(i));
      c.segments.push_back({s.Required("start_s").Number(),
                            {s.Required("vx_mps").Number(), s.Required("vy_mps").Number(),
                             s.Required("yaw_rate_radps").Number()}});
    }
  }
  return c;
}

TerrainParams ReadParams(const JsonValue& value) {
  const JsonFields f = Object(value);
  TerrainParams params;
  for (const auto& [name, unused] : f.object().items()) params.emplace_back(name, f.Required(name).Number());
  return params;
}

SweepPoint ReadSweep(const JsonValue& value) {
  const JsonFields f = Object(value);
  SweepPoint sweep{f.Required("parameter").String(), f.Required("value").Number()};
  if (sweep.parameter.empty() || sweep.parameter == "difficulty") f.Fail("parameter", "must name a swept parameter");
  return sweep;
}

EpisodeRow ReadEpisode(const JsonValue& value) {
  const JsonFields f = Object(value);
  EpisodeRow e;
  e.id = f.Required("id").String();
  e.robot = f.Required("robot").String();
  e.policy = f.Required("policy").String();
  e.terrain_type = f.Required("terrain_type").String();
  e.difficulty = f.Required("difficulty").Number();
  if (const auto v = f.Optional("terrain_params")) e.terrain_params = ReadParams(*v);
  if (const auto v = f.Optional("sweep")) e.sweep = ReadSweep(*v);
  if (const auto v = f.Optional("command")) e.command = ReadCommand(*v);
  e.seed = f.Required("seed").Unsigned();
  const std::string status = f.Required("status").String();
  const std::optional<EpisodeStatus> parsed = ParseEpisodeStatus(status);
  if (!parsed)
    f.Fail("status", "must be one of completed, fell, left_terrain, diverged, error (got \"" + status + "\")");
  e.status = *parsed;
  e.message = OptString(f, "message");
  e.trace = OptString(f, "trace");
  if (const auto v = f.Optional("unstable_pd_gains_ratio")) {
    e.unstable_pd_gains_ratio = v->NumberOrNull();
    if (!e.unstable_pd_gains_ratio) e.unstable_pd_gains_ratio = std::numeric_limits<double>::infinity();
  }
  const JsonFields m = Object(f.Required("metrics"));
  const auto why = f.Optional("metric_status");
  const std::optional<JsonFields> reasons = why ? std::optional<JsonFields>(Object(*why)) : std::nullopt;
  for (const auto& [name, unused] : m.object().items()) {
    const std::optional<double> v = m.Required(name).NumberOrNull();
    if (v) {
      if (const metrics::MetricInfo* info = Registry().Find(name);
          info != nullptr && !(*v >= info->range.lower && *v <= info->range.upper)) {
        m.Fail(name, FormatNumber(*v) + " is outside the metric's range [" + FormatNumber(info->range.lower) + ", " +
                         FormatNumber(info->range.upper) + "] (docs/metrics.md)");
      }
      e.metrics[name] = metrics::MetricValue::Of(*v);
    } else {
      const std::string reason = reasons && reasons->Has(name) ? reasons->Required(name).String() : "null";
      e.metrics[name] = metrics::MetricValue::Missing(reason);
    }
  }
  return e;
}

metrics::MetricSummary ReadSummary(const JsonValue& value) {
  const JsonFields f = Object(value);
  metrics::MetricSummary s;
  s.n = Int(f.Required("n"));
  if (const auto v = f.Optional("n_missing")) s.n_missing = Int(*v);
  s.mean = f.Required("mean").NumberOrNull();
  s.std = OptNumberOrNull(f, "std");
  s.median = OptNumberOrNull(f, "median");
  s.ci_low = OptNumberOrNull(f, "ci_low");
  s.ci_high = OptNumberOrNull(f, "ci_high");
  return s;
}

AggregateRow ReadAggregate(const JsonValue& value) {
  const JsonFields f = Object(value);
  AggregateRow a;
  a.key.robot = f.Required("robot").String();
  a.key.policy = f.Required("policy").String();
  a.key.terrain_type = f.Required("terrain_type").String();
  a.key.difficulty = f.Required("difficulty").Number();
  a.key.command = f.Required("command").String();
  if (const auto v = f.Optional("sweep")) a.key.sweep = ReadSweep(*v);
  if (const auto v = f.Optional("terrain_params")) a.terrain_params = ReadParams(*v);
  a.n_episodes = Count(f.Required("n_episodes"), 1.0);
  if (const auto v = f.Optional("identical_across_seeds")) a.identical_across_seeds = v->Bool();
  if (const auto v = f.Optional("status_counts")) {
    const JsonFields counts = Object(*v);
    for (const auto& [status, n] : counts.object().items()) a.status_counts[status] = Count(counts.Required(status));
  }
  const JsonFields s = Object(f.Required("success_rate"));
  a.success_rate.successes = Count(s.Required("successes"));
  a.success_rate.n = Count(s.Required("n"));
  if (a.success_rate.successes > a.success_rate.n) s.Fail("successes", "is more than n");
  a.success_rate.rate = Fraction(s.Required("value"));
  a.success_rate.lower = Fraction(s.Required("lower"));
  a.success_rate.upper = Fraction(s.Required("upper"));
  if (const auto v = f.Optional("metrics")) {
    const JsonFields m = Object(*v);
    for (const auto& [name, summary] : m.object().items()) a.metrics[name] = ReadSummary(m.Required(name));
  }
  return a;
}

metrics::ThresholdStatus ParseThresholdStatus(const JsonValue& value) {
  using metrics::ThresholdStatus;
  const std::string text = value.String();
  for (ThresholdStatus s : {ThresholdStatus::kCrossed, ThresholdStatus::kBelowRange, ThresholdStatus::kAboveRange,
                            ThresholdStatus::kNoData}) {
    if (metrics::ToString(s) == text) return s;
  }
  value.Fail("must be one of crossed, below_range, above_range, no_data (got \"" + text + "\")");
}

ThresholdRow ReadThreshold(const JsonValue& value) {
  const JsonFields f = Object(value);
  ThresholdRow t;
  t.robot = f.Required("robot").String();
  t.policy = f.Required("policy").String();
  t.terrain_type = f.Required("terrain_type").String();
  t.command = OptString(f, "command");
  if (f.Has("axis")) {
    t.axis = f.Required("axis").String();
    if (t.axis.empty() || t.axis == "difficulty") f.Fail("axis", "must name a swept parameter (absent: difficulty)");
    t.at_difficulty = f.Required("at_difficulty").Number();
  }
  t.threshold.level = f.Required("level").Number();
  t.threshold.status = ParseThresholdStatus(f.Required("status"));
  t.threshold.difficulty = f.Required(t.axis == "difficulty" ? "difficulty" : "value").NumberOrNull();
  t.threshold.lower = OptNumberOrNull(f, "lower");
  t.threshold.upper = OptNumberOrNull(f, "upper");
  if (const auto v = f.Optional("params")) {
    const JsonFields p = Object(*v);
    for (const auto& [name, unused] : p.object().items()) {
      const JsonFields e = Object(p.Required(name));
      t.params.push_back(
          {name, e.Required("value").NumberOrNull(), OptNumberOrNull(e, "lower"), OptNumberOrNull(e, "upper")});
    }
  }
  return t;
}

}  // namespace

std::string ResultsToJsonString(const Results& results) {
  ojson j;
  j["schema_version"] = results.schema_version;
  j["context"] = ContextToJson(results.context);
  j["episodes"] = ojson::array();
  for (const EpisodeRow& e : results.episodes) j["episodes"].push_back(EpisodeToJson(e));
  j["aggregates"] = ojson::array();
  for (const AggregateRow& a : results.aggregates) j["aggregates"].push_back(AggregateToJson(a));
  j["thresholds"] = ojson::array();
  for (const ThresholdRow& t : results.thresholds) j["thresholds"].push_back(ThresholdToJson(t));
  j["leaderboard"] = LeaderboardToJson(BuildLeaderboard(results.episodes));
  // Non-finite numbers were mapped to null above; error_handler "strict" would reject invalid UTF-8 in messages,
  // "replace" keeps a run whose episode message holds odd bytes writable.
  return j.dump(2, ' ', false, ojson::error_handler_t::replace) + "\n";
}

void WriteResultsJson(const Results& results, const std::string& path) {
  WriteFileAtomically(path, ResultsToJsonString(results));
}

std::string EpisodeToJsonLine(const EpisodeRow& episode) { return EpisodeToJson(episode).dump(); }

EpisodeRow EpisodeFromJsonLine(const std::string& line, const std::string& source) {
  const json j = ParseJson(line, source);
  return ReadEpisode(JsonValue(j, source, ""));
}

Results ResultsFromJsonString(const std::string& text, const std::string& source) {
  const json j = ParseJson(text, source);
  const JsonFields f(j, source, "");
  Results out;
  out.schema_version = Int(f.Required("schema_version"));
  if (out.schema_version < 1 || out.schema_version > kResultsSchemaVersion) {
    f.Fail("schema_version", "version " + std::to_string(out.schema_version) + " is not supported (this reader knows " +
                                 std::to_string(kResultsSchemaVersion) + ")");
  }
  out.context = ReadContext(f.Required("context"));
  const JsonValue episodes = f.Required("episodes");
  std::set<std::string> ids;
  for (size_t i = 0; i < episodes.ArraySize(); ++i) {
    out.episodes.push_back(ReadEpisode(episodes.Element(i)));
    if (!ids.insert(out.episodes.back().id).second) {
      f.Fail(IndexedPath("episodes", i) + ".id", "'" + out.episodes.back().id + "' is listed twice");
    }
  }
  if (const auto v = f.Optional("aggregates")) {
    for (size_t i = 0; i < v->ArraySize(); ++i) out.aggregates.push_back(ReadAggregate(v->Element(i)));
  }
  if (const auto v = f.Optional("thresholds")) {
    for (size_t i = 0; i < v->ArraySize(); ++i) out.thresholds.push_back(ReadThreshold(v->Element(i)));
  }
  return out;
}

Results ReadResultsJson(const std::string& path) {
  return ResultsFromJsonString(ReadInputFile(path, "the file"), path);
}

}  // namespace locobench::reports
