#include "reports/compare_json.h"

#include <cmath>
#include <nlohmann/json.hpp>

namespace locobench::reports {
namespace {

using Json = nlohmann::ordered_json;

Json Number(const std::optional<double>& v) { return v && std::isfinite(*v) ? Json(*v) : Json(nullptr); }

Json CellJson(const AggregateKey& k) {
  Json out{{"robot", k.robot}, {"policy", k.policy}, {"terrain_type", k.terrain_type}, {"difficulty", k.difficulty}};
  if (!k.sweep.empty()) out["sweep"] = {{"parameter", k.sweep.parameter}, {"value", k.sweep.value}};
  out["command"] = k.command;
  return out;
}

Json SuccessJson(const SuccessComparison& s) {
  return Json{{"n", s.n},
              {"successes_a", s.successes_a},
              {"successes_b", s.successes_b},
              {"a_only", s.a_only},
              {"b_only", s.b_only},
              {"rate_a", Number(s.rate_a)},
              {"rate_b", Number(s.rate_b)},
              {"drop", Number(s.drop)},
              {"p_value", s.p_value}};
}

Json MetricJson(const MetricComparison& m) {
  return Json{{"metric", m.metric},
              {"n", m.n},
              {"mean_a", Number(m.mean_a)},
              {"mean_b", Number(m.mean_b)},
              {"mean_difference", Number(m.mean_difference)},
              {"ci_low", Number(m.ci_low)},
              {"ci_high", Number(m.ci_high)},
              {"verdict", m.verdict}};
}

Json BoundsJson(const ThresholdBounds& b) {
  return Json{{"status", metrics::ToString(b.threshold.status)},
              {"difficulty", Number(b.threshold.difficulty)},
              {"lower", Number(b.threshold.lower)},
              {"upper", Number(b.threshold.upper)},
              {"point_bound", b.point},
              {"lower_bound", Number(b.lower)},
              {"upper_bound", Number(b.upper)}};
}

Json PerDifficultyJson(const ThresholdComparison& t) {
  Json out = Json::object();
  for (const auto& [name, value] : t.per_difficulty) out[name] = value;
  return out;
}

}  // namespace

std::string ComparisonToJsonString(const Comparison& c, const std::vector<GateRule>& rules,
                                   const std::vector<GateCheck>& checks, bool allow_underpowered) {
  Json out;
  out["schema_version"] = kCompareSchemaVersion;
  out["a"] = c.a_label;
  out["b"] = c.b_label;
  out["verdict"] = GatePassed(checks, allow_underpowered) ? "pass"
                   : GatePassed(checks, true)             ? "underpowered"
                                                          : "regression";
  out["allow_underpowered"] = allow_underpowered;
  out["pairs"] = c.pairs();
  Json& rule_list = out["rules"] = Json::array();
  for (const GateRule& r : rules) {
    const bool metric = r.kind == RuleKind::kMetricWorse;
    const bool parameter = r.kind == RuleKind::kThresholdDrop && !r.metric.empty();
    rule_list.push_back(Json{{"rule", r.text},
                             {"kind", ToString(r.kind)},
                             {"metric", metric ? Json(r.metric) : Json(nullptr)},
                             {"parameter", parameter ? Json(r.metric) : Json(nullptr)},
                             {"magnitude", r.magnitude}});
  }
  Json& check_list = out["checks"] = Json::array();
  for (const GateCheck& k : checks) {
    check_list.push_back(Json{{"rule", k.rule},
                              {"kind", ToString(k.kind)},
                              {"subject", k.subject},
                              {"result", ToString(k.result)},
                              {"detectable", !k.detectable                  ? Json(nullptr)
                                             : std::isfinite(*k.detectable) ? Json(*k.detectable)
                                                                            : Json("none")},
                              {"message", k.message}});
  }
  Json& cells = out["cells"] = Json::array();
  for (const CellComparison& cell : c.cells) {
    Json j = CellJson(cell.key);
    j["pairs"] = cell.pairs;
    j["errors_a"] = cell.errors_a;
    j["errors_b"] = cell.errors_b;
    j["unscored"] = cell.unscored;
    j["success"] = SuccessJson(cell.success);
    Json& metrics = j["metrics"] = Json::array();
    for (const MetricComparison& m : cell.metrics) metrics.push_back(MetricJson(m));
    cells.push_back(std::move(j));
  }
  Json& thresholds = out["thresholds"] = Json::array();
  for (const ThresholdComparison& t : c.thresholds) {
    Json row{{"robot", t.robot}, {"policy", t.policy}, {"terrain_type", t.terrain_type}, {"command", t.command}};
    if (t.axis != "difficulty") {
      row["axis"] = t.axis;
      row["at_difficulty"] = t.at_difficulty;
    }
    row["a"] = BoundsJson(t.a);
    row["b"] = BoundsJson(t.b);
    row["drop"] = t.drop;
    row["significant"] = t.significant;
    row["per_difficulty"] = PerDifficultyJson(t);
    thresholds.push_back(std::move(row));
  }
  const auto keys = [](const std::vector<AggregateKey>& ks) {
    Json list = Json::array();
    for (const AggregateKey& k : ks) list.push_back(CellJson(k));
    return list;
  };
  out["only_in_a"] = keys(c.only_in_a);
  out["only_in_b"] = keys(c.only_in_b);
  out["unpaired_a"] = c.unpaired_a;
  out["unpaired_b"] = c.unpaired_b;
  return out.dump(2) + "\n";
}

}  // namespace locobench::reports
