#include "reports/results_json.h"

#include <cmath>

#include "common/error.h"
#include "common/json_fields.h"
#include "reports/atomic_file.h"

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

ojson EpisodeToJson(const EpisodeRow& e) {
  ojson j;
  j["id"] = e.id;
  j["robot"] = e.robot;
  j["policy"] = e.policy;
  j["terrain_type"] = e.terrain_type;
  j["difficulty"] = Num(e.difficulty);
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
  return j;
}

ojson SummaryToJson(const metrics::MetricSummary& s) {
  return {{"n", s.n},           {"n_missing", s.n_missing}, {"mean", Num(s.mean)},      {"std", Num(s.std)},
          {"median", Num(s.median)}, {"ci_low", Num(s.ci_low)}, {"ci_high", Num(s.ci_high)}};
}

ojson AggregateToJson(const AggregateRow& a) {
  ojson j;
  j["robot"] = a.key.robot;
  j["policy"] = a.key.policy;
  j["terrain_type"] = a.key.terrain_type;
  j["difficulty"] = Num(a.key.difficulty);
  j["command"] = a.key.command;
  j["n_episodes"] = a.n_episodes;
  j["status_counts"] = ojson::object();
  for (const auto& [status, n] : a.status_counts) j["status_counts"][status] = n;
  j["success_rate"] = {{"successes", a.success_rate.successes}, {"n", a.success_rate.n},
                       {"value", Num(a.success_rate.rate)},     {"lower", Num(a.success_rate.lower)},
                       {"upper", Num(a.success_rate.upper)}};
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
  j["level"] = Num(t.threshold.level);
  j["status"] = metrics::ToString(t.threshold.status);
  j["difficulty"] = Num(t.threshold.difficulty);
  j["lower"] = Num(t.threshold.lower);
  j["upper"] = Num(t.threshold.upper);
  return j;
}

// ---- reading ----

// Field access with the path of the field in every error, e.g. "episodes[3].metrics.distance_m".
class Reader {
 public:
  explicit Reader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void Fail(const std::string& field, const std::string& what) const {
    throw InputError(source_, field, what);
  }
  static std::string Key(const std::string& path, const std::string& key) { return path.empty() ? key : path + "." + key; }
  static std::string Index(const std::string& path, size_t i) { return path + "[" + std::to_string(i) + "]"; }

  const json& Object(const json& j, const std::string& path) const {
    if (!j.is_object()) Fail(path, "must be an object");
    return j;
  }
  const json& Array(const json& j, const std::string& path) const {
    if (!j.is_array()) Fail(path, "must be an array");
    return j;
  }
  // Required member of an object.
  const json& Required(const json& obj, const std::string& path, const std::string& key) const {
    const auto it = obj.find(key);
    if (it == obj.end()) Fail(Key(path, key), "missing");
    return *it;
  }
  // Optional member; nullptr when absent.
  static const json* Optional(const json& obj, const std::string& key) {
    const auto it = obj.find(key);
    return it == obj.end() ? nullptr : &*it;
  }
  std::string String(const json& j, const std::string& path) const {
    if (!j.is_string()) Fail(path, "must be a string");
    return j.get<std::string>();
  }
  double Number(const json& j, const std::string& path) const {
    if (!j.is_number()) Fail(path, "must be a number");
    return j.get<double>();
  }
  std::optional<double> NumberOrNull(const json& j, const std::string& path) const {
    if (j.is_null()) return std::nullopt;
    return Number(j, path);
  }
  int Int(const json& j, const std::string& path) const {
    if (!j.is_number_integer()) Fail(path, "must be an integer");
    return j.get<int>();
  }
  std::uint64_t UInt(const json& j, const std::string& path) const {
    if (!j.is_number_unsigned() && !(j.is_number_integer() && j.get<std::int64_t>() >= 0)) {
      Fail(path, "must be a non-negative integer");
    }
    return j.get<std::uint64_t>();
  }
  // Convenience: required member of a given kind.
  std::string ReqString(const json& o, const std::string& p, const std::string& k) const {
    return String(Required(o, p, k), Key(p, k));
  }
  double ReqNumber(const json& o, const std::string& p, const std::string& k) const {
    return Number(Required(o, p, k), Key(p, k));
  }
  std::optional<double> ReqNumberOrNull(const json& o, const std::string& p, const std::string& k) const {
    return NumberOrNull(Required(o, p, k), Key(p, k));
  }
  int ReqInt(const json& o, const std::string& p, const std::string& k) const { return Int(Required(o, p, k), Key(p, k)); }
  std::string OptString(const json& o, const std::string& p, const std::string& k) const {
    const json* v = Optional(o, k);
    return v ? String(*v, Key(p, k)) : std::string();
  }

 private:
  std::string source_;
};

Context ReadContext(const Reader& r, const json& j, const std::string& p) {
  r.Object(j, p);
  Context c;
  c.locobench_version = r.OptString(j, p, "locobench_version");
  c.git_commit = r.OptString(j, p, "git_commit");
  c.build_type = r.OptString(j, p, "build_type");
  c.bullet_version = r.OptString(j, p, "bullet_version");
  c.host = r.OptString(j, p, "host");
  c.cpu = r.OptString(j, p, "cpu");
  c.created_utc = r.OptString(j, p, "created_utc");
  if (const json* v = Reader::Optional(j, "jobs")) c.jobs = r.Int(*v, Reader::Key(p, "jobs"));
  if (const json* v = Reader::Optional(j, "suite")) c.suite = r.Object(*v, Reader::Key(p, "suite"));
  if (const json* v = Reader::Optional(j, "seeds")) {
    const std::string sp = Reader::Key(p, "seeds");
    r.Array(*v, sp);
    for (size_t i = 0; i < v->size(); ++i) c.seeds.push_back(r.UInt((*v)[i], Reader::Index(sp, i)));
  }
  return c;
}

Command ReadCommand(const Reader& r, const json& j, const std::string& p) {
  r.Object(j, p);
  Command c;
  c.name = r.ReqString(j, p, "name");
  if (const json* v = Reader::Optional(j, "segments")) {
    const std::string sp = Reader::Key(p, "segments");
    r.Array(*v, sp);
    for (size_t i = 0; i < v->size(); ++i) {
      const std::string ip = Reader::Index(sp, i);
      const json& s = r.Object((*v)[i], ip);
      c.segments.push_back({r.ReqNumber(s, ip, "start_s"),
                            {r.ReqNumber(s, ip, "vx_mps"), r.ReqNumber(s, ip, "vy_mps"),
                             r.ReqNumber(s, ip, "yaw_rate_radps")}});
    }
  }
  return c;
}

EpisodeRow ReadEpisode(const Reader& r, const json& j, const std::string& p) {
  r.Object(j, p);
  EpisodeRow e;
  e.id = r.ReqString(j, p, "id");
  e.robot = r.ReqString(j, p, "robot");
  e.policy = r.ReqString(j, p, "policy");
  e.terrain_type = r.ReqString(j, p, "terrain_type");
  e.difficulty = r.ReqNumber(j, p, "difficulty");
  if (const json* v = Reader::Optional(j, "command")) e.command = ReadCommand(r, *v, Reader::Key(p, "command"));
  e.seed = r.UInt(r.Required(j, p, "seed"), Reader::Key(p, "seed"));
  const std::string status = r.ReqString(j, p, "status");
  const std::optional<EpisodeStatus> parsed = ParseEpisodeStatus(status);
  if (!parsed) r.Fail(Reader::Key(p, "status"), "must be one of completed, fell, diverged, error (got \"" + status + "\")");
  e.status = *parsed;
  e.message = r.OptString(j, p, "message");
  e.trace = r.OptString(j, p, "trace");
  const std::string mp = Reader::Key(p, "metrics");
  const json& m = r.Object(r.Required(j, p, "metrics"), mp);
  const json* why = Reader::Optional(j, "metric_status");
  if (why) r.Object(*why, Reader::Key(p, "metric_status"));
  for (const auto& [name, value] : m.items()) {
    const std::optional<double> v = r.NumberOrNull(value, Reader::Key(mp, name));
    if (v) {
      e.metrics[name] = metrics::MetricValue::Of(*v);
    } else {
      std::string reason = "null";
      if (why && why->contains(name)) reason = r.String((*why)[name], Reader::Key(Reader::Key(p, "metric_status"), name));
      e.metrics[name] = metrics::MetricValue::Missing(reason);
    }
  }
  return e;
}

metrics::MetricSummary ReadSummary(const Reader& r, const json& j, const std::string& p) {
  r.Object(j, p);
  metrics::MetricSummary s;
  s.n = r.ReqInt(j, p, "n");
  if (const json* v = Reader::Optional(j, "n_missing")) s.n_missing = r.Int(*v, Reader::Key(p, "n_missing"));
  s.mean = r.ReqNumberOrNull(j, p, "mean");
  if (const json* v = Reader::Optional(j, "std")) s.std = r.NumberOrNull(*v, Reader::Key(p, "std"));
  if (const json* v = Reader::Optional(j, "median")) s.median = r.NumberOrNull(*v, Reader::Key(p, "median"));
  if (const json* v = Reader::Optional(j, "ci_low")) s.ci_low = r.NumberOrNull(*v, Reader::Key(p, "ci_low"));
  if (const json* v = Reader::Optional(j, "ci_high")) s.ci_high = r.NumberOrNull(*v, Reader::Key(p, "ci_high"));
  return s;
}

AggregateRow ReadAggregate(const Reader& r, const json& j, const std::string& p) {
  r.Object(j, p);
  AggregateRow a;
  a.key.robot = r.ReqString(j, p, "robot");
  a.key.policy = r.ReqString(j, p, "policy");
  a.key.terrain_type = r.ReqString(j, p, "terrain_type");
  a.key.difficulty = r.ReqNumber(j, p, "difficulty");
  a.key.command = r.ReqString(j, p, "command");
  a.n_episodes = r.ReqInt(j, p, "n_episodes");
  if (const json* v = Reader::Optional(j, "status_counts")) {
    const std::string sp = Reader::Key(p, "status_counts");
    r.Object(*v, sp);
    for (const auto& [status, n] : v->items()) a.status_counts[status] = r.Int(n, Reader::Key(sp, status));
  }
  const std::string sp = Reader::Key(p, "success_rate");
  const json& s = r.Object(r.Required(j, p, "success_rate"), sp);
  a.success_rate.successes = r.ReqInt(s, sp, "successes");
  a.success_rate.n = r.ReqInt(s, sp, "n");
  a.success_rate.rate = r.ReqNumberOrNull(s, sp, "value");
  a.success_rate.lower = r.ReqNumberOrNull(s, sp, "lower");
  a.success_rate.upper = r.ReqNumberOrNull(s, sp, "upper");
  if (const json* v = Reader::Optional(j, "metrics")) {
    const std::string mp = Reader::Key(p, "metrics");
    r.Object(*v, mp);
    for (const auto& [name, summary] : v->items()) a.metrics[name] = ReadSummary(r, summary, Reader::Key(mp, name));
  }
  return a;
}

metrics::ThresholdStatus ParseThresholdStatus(const Reader& r, const std::string& text, const std::string& path) {
  using metrics::ThresholdStatus;
  for (ThresholdStatus s : {ThresholdStatus::kCrossed, ThresholdStatus::kBelowRange, ThresholdStatus::kAboveRange,
                            ThresholdStatus::kNoData}) {
    if (metrics::ToString(s) == text) return s;
  }
  r.Fail(path, "must be one of crossed, below_range, above_range, no_data (got \"" + text + "\")");
}

ThresholdRow ReadThreshold(const Reader& r, const json& j, const std::string& p) {
  r.Object(j, p);
  ThresholdRow t;
  t.robot = r.ReqString(j, p, "robot");
  t.policy = r.ReqString(j, p, "policy");
  t.terrain_type = r.ReqString(j, p, "terrain_type");
  t.command = r.OptString(j, p, "command");
  t.threshold.level = r.ReqNumber(j, p, "level");
  t.threshold.status = ParseThresholdStatus(r, r.ReqString(j, p, "status"), Reader::Key(p, "status"));
  t.threshold.difficulty = r.ReqNumberOrNull(j, p, "difficulty");
  if (const json* v = Reader::Optional(j, "lower")) t.threshold.lower = r.NumberOrNull(*v, Reader::Key(p, "lower"));
  if (const json* v = Reader::Optional(j, "upper")) t.threshold.upper = r.NumberOrNull(*v, Reader::Key(p, "upper"));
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
  // Non-finite numbers were mapped to null above; error_handler "strict" would reject invalid UTF-8 in messages,
  // "replace" keeps a run whose episode message holds odd bytes writable.
  return j.dump(2, ' ', false, ojson::error_handler_t::replace) + "\n";
}

void WriteResultsJson(const Results& results, const std::string& path) {
  WriteFileAtomically(path, ResultsToJsonString(results));
}

std::string EpisodeToJsonLine(const EpisodeRow& episode) { return EpisodeToJson(episode).dump(); }

EpisodeRow EpisodeFromJsonLine(const std::string& line, const std::string& source) {
  return ReadEpisode(Reader(source), ParseJson(line, source), "");
}

Results ResultsFromJsonString(const std::string& text, const std::string& source) {
  const json j = ParseJson(text, source);
  const Reader r(source);
  r.Object(j, "");
  Results out;
  out.schema_version = r.ReqInt(j, "", "schema_version");
  if (out.schema_version < 1 || out.schema_version > kResultsSchemaVersion) {
    r.Fail("schema_version", "version " + std::to_string(out.schema_version) + " is not supported (this reader knows " +
                                 std::to_string(kResultsSchemaVersion) + ")");
  }
  out.context = ReadContext(r, r.Required(j, "", "context"), "context");
  const json& episodes = r.Array(r.Required(j, "", "episodes"), "episodes");
  for (size_t i = 0; i < episodes.size(); ++i) out.episodes.push_back(ReadEpisode(r, episodes[i], Reader::Index("episodes", i)));
  if (const json* v = Reader::Optional(j, "aggregates")) {
    r.Array(*v, "aggregates");
    for (size_t i = 0; i < v->size(); ++i) out.aggregates.push_back(ReadAggregate(r, (*v)[i], Reader::Index("aggregates", i)));
  }
  if (const json* v = Reader::Optional(j, "thresholds")) {
    r.Array(*v, "thresholds");
    for (size_t i = 0; i < v->size(); ++i) out.thresholds.push_back(ReadThreshold(r, (*v)[i], Reader::Index("thresholds", i)));
  }
  return out;
}

Results ReadResultsJson(const std::string& path) { return ResultsFromJsonString(ReadFileToString(path), path); }

}  // namespace locobench::reports
