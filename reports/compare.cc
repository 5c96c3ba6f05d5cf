#include "reports/compare.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <tuple>

#include "common/error.h"
#include "common/json_fields.h"
#include "metrics/statistics.h"
#include "reports/aggregation.h"

namespace locobench::reports {
namespace {

// What an episode pairs by: its id, or, across policies, everything in the id but the policy.
std::string PairingKey(const EpisodeRow& e, bool across_policies) {
  if (!across_policies) return e.id;
  return e.robot + "\n" + e.terrain_type + "\n" + FormatNumber(e.difficulty) + "\n" + e.sweep.parameter + "=" +
         FormatNumber(e.sweep.value) + "\n" + e.command.name + "\n" + std::to_string(e.seed);
}

bool Succeeded(const EpisodeRow& e) {
  const auto it = e.metrics.find("success");
  return it != e.metrics.end() && it->second.value && *it->second.value >= 0.5;
}

struct Pair {
  const EpisodeRow* a;
  const EpisodeRow* b;
};

SuccessComparison CompareSuccess(const std::vector<Pair>& scored) {
  SuccessComparison s;
  s.n = static_cast<int>(scored.size());
  for (const Pair& p : scored) {
    const bool a = Succeeded(*p.a), b = Succeeded(*p.b);
    s.successes_a += a;
    s.successes_b += b;
    s.a_only += a && !b;
    s.b_only += b && !a;
  }
  if (s.n > 0) {
    s.rate_a = static_cast<double>(s.successes_a) / s.n;
    s.rate_b = static_cast<double>(s.successes_b) / s.n;
    s.drop = *s.rate_a - *s.rate_b;
  }
  s.p_value = metrics::McNemarExactPValue(s.a_only, s.b_only);
  return s;
}

MetricComparison CompareMetric(const std::string& name, const std::vector<Pair>& scored,
                               const metrics::MetricRegistry& registry) {
  MetricComparison m;
  m.metric = name;
  metrics::MetricRange range = metrics::kUnbounded;
  if (const metrics::MetricInfo* info = registry.Find(name)) {
    m.better = info->better;
    range = info->range;
  }
  std::vector<double> a, b, d;
  for (const Pair& p : scored) {
    const auto ia = p.a->metrics.find(name), ib = p.b->metrics.find(name);
    if (ia == p.a->metrics.end() || ib == p.b->metrics.end() || !ia->second.value || !ib->second.value) continue;
    a.push_back(*ia->second.value);
    b.push_back(*ib->second.value);
    d.push_back(*ib->second.value - *ia->second.value);
  }
  m.n = static_cast<int>(d.size());
  if (m.n >= 1) {
    m.mean_a = metrics::Mean(a);
    m.mean_b = metrics::Mean(b);
    m.mean_difference = metrics::Mean(d);
  }
  if (m.n < 2) {
    m.verdict = "n/a";
    return m;
  }
  // A difference of a bounded metric lies within ±(upper − lower): a fraction's within [−1, 1].
  const double span = range.upper - range.lower;
  const metrics::Interval ci = metrics::MeanInterval95(d);
  m.ci_low = std::max(ci.lower, -span);
  m.ci_high = std::min(ci.upper, span);
  if (ci.lower <= 0.0 && ci.upper >= 0.0) {
    m.verdict = "same";
  } else if (m.better == metrics::Better::kNeither) {
    m.verdict = "changed";
  } else {
    m.verdict = (ci.lower > 0.0) == (m.better == metrics::Better::kHigher) ? "better" : "worse";
  }
  return m;
}

// The episodes of one side that take part, by pairing key; a repeated key is an input error.
std::map<std::string, const EpisodeRow*> IndexSide(const CompareSide& side, bool across_policies) {
  LOCO_DEMAND(side.episodes != nullptr, "CompareEpisodes: a side without episodes");
  std::map<std::string, const EpisodeRow*> index;
  for (const EpisodeRow& e : *side.episodes) {
    if (!side.policy.empty() && e.policy != side.policy) continue;
    if (!index.emplace(PairingKey(e, across_policies), &e).second) {
      const std::string what = across_policies ? "two episodes of policy " + side.policy + " (" + e.id +
                                                     ") share robot, terrain, difficulty, sweep point, command and seed"
                                               : "episode id " + e.id + " appears twice";
      throw InputError(side.label, "episodes", what + ": the results cannot be paired");
    }
  }
  return index;
}

AggregateKey CellOf(const EpisodeRow& e, const std::string& policy_label) {
  return AggregateKey{
      e.robot, policy_label.empty() ? e.policy : policy_label, e.terrain_type, e.difficulty, e.sweep, e.command.name};
}

// The threshold curves of one side's scored episodes, the policy field set to the cell's label.
// One side's episodes, a two-policy comparison's named by its label ("a vs b") so that the sides line up.
std::vector<EpisodeRow> SideRows(const std::vector<const EpisodeRow*>& episodes, const std::string& label) {
  std::vector<EpisodeRow> rows;
  for (const EpisodeRow* e : episodes) {
    rows.push_back(*e);
    if (!label.empty()) rows.back().policy = label;
  }
  return rows;
}

// Each swept parameter's change per unit of difficulty between the curve's easiest and hardest points.
std::vector<std::pair<std::string, double>> PerDifficulty(const std::vector<const AggregateRow*>& curve,
                                                          const std::vector<std::string>& swept) {
  std::vector<std::pair<std::string, double>> out;
  if (curve.empty() || curve.back()->key.difficulty <= curve.front()->key.difficulty) return out;
  const AggregateRow &lo = *curve.front(), &hi = *curve.back();  // Curves: in axis order
  const auto value = [](const AggregateRow& r, const std::string& name) -> std::optional<double> {
    for (const auto& [n, v] : r.terrain_params) {
      if (n == name) return v;
    }
    return std::nullopt;
  };
  for (const std::string& name : swept) {
    const std::optional<double> p_lo = value(lo, name), p_hi = value(hi, name);
    if (p_lo && p_hi) out.emplace_back(name, (*p_hi - *p_lo) / (hi.key.difficulty - lo.key.difficulty));
  }
  return out;
}

// The curve's rows; on an axis that is harder when lower (friction) with their values negated, so that bounds and
// drops are taken where every rule of the difficulty axis holds (NegateBounds gives them back).
std::vector<AggregateRow> CurveRows(const std::vector<const AggregateRow*>& curve, bool negate) {
  std::vector<AggregateRow> out;
  for (const AggregateRow* r : curve) {
    out.push_back(*r);
    if (negate) out.back().key.sweep.value = -r->key.sweep.value;
  }
  return out;
}

ThresholdBounds NegateBounds(const ThresholdBounds& bounds, const metrics::Threshold& threshold) {
  return {threshold, -bounds.point, -bounds.upper, -bounds.lower};
}

std::vector<ThresholdComparison> CompareThresholds(const std::vector<AggregateRow>& agg_a,
                                                   const std::vector<AggregateRow>& agg_b) {
  const auto curves_a = Curves(agg_a), curves_b = Curves(agg_b);
  std::map<CurveKey, metrics::Threshold> thresholds_b;
  for (const ThresholdRow& t : BuildThresholds(agg_b)) thresholds_b[CurveOf(t)] = t.threshold;
  std::vector<ThresholdComparison> out;
  for (const ThresholdRow& t : BuildThresholds(agg_a)) {
    const CurveKey key = CurveOf(t);
    const auto tb = thresholds_b.find(key);
    if (tb == thresholds_b.end() || t.threshold.status == metrics::ThresholdStatus::kNoData ||
        tb->second.status == metrics::ThresholdStatus::kNoData) {
      continue;
    }
    ThresholdComparison c;
    AssignCurve(key, &c);
    const bool flip = HarderWhenLower(key.axis);
    c.a = BoundThreshold(flip ? NegateThreshold(t.threshold) : t.threshold, CurveRows(curves_a.at(key), flip));
    c.b = BoundThreshold(flip ? NegateThreshold(tb->second) : tb->second, CurveRows(curves_b.at(key), flip));
    c.drop = c.a.point - c.b.point;
    c.significant = c.b.upper < c.a.lower;
    if (flip) {
      c.a = NegateBounds(c.a, t.threshold);
      c.b = NegateBounds(c.b, tb->second);
    }
    if (key.axis == "difficulty") {
      c.per_difficulty = PerDifficulty(curves_a.at(key), SweptParams(agg_a, t.terrain_type));
    } else {
      c.per_difficulty = {{key.axis, 1.0}};  // the threshold is in the parameter's unit already
    }
    out.push_back(std::move(c));
  }
  return out;
}

}  // namespace

int Comparison::pairs() const {
  int n = 0;
  for (const CellComparison& c : cells) n += c.pairs;
  return n;
}

ThresholdBounds BoundThreshold(const metrics::Threshold& threshold, const std::vector<AggregateRow>& curve) {
  std::vector<const AggregateRow*> points;
  for (const AggregateRow& r : curve) {
    if (r.success_rate.n > 0) points.push_back(&r);
  }
  LOCO_DEMAND(!points.empty(), "BoundThreshold: a curve without data");
  std::sort(points.begin(), points.end(),
            [](const AggregateRow* x, const AggregateRow* y) { return AxisValue(x->key) < AxisValue(y->key); });
  ThresholdBounds b;
  b.threshold = threshold;
  const metrics::AxisBounds axis =
      metrics::BoundOnAxis(threshold, AxisValue(points.front()->key), AxisValue(points.back()->key),
                           {0.0, points.front()->success_rate.successes, points.front()->success_rate.n});
  b.point = axis.point;
  b.lower = axis.lower;
  b.upper = axis.upper;
  return b;
}

Comparison CompareEpisodes(const CompareSide& a, const CompareSide& b, const std::vector<std::string>& metric_names) {
  const bool across_policies = !a.policy.empty() || !b.policy.empty();
  const std::string policy_label = across_policies ? a.policy + " vs " + b.policy : "";
  const std::map<std::string, const EpisodeRow*> index_a = IndexSide(a, across_policies);
  const std::map<std::string, const EpisodeRow*> index_b = IndexSide(b, across_policies);

  Comparison out;
  out.a_label = a.label;
  out.b_label = b.label;
  std::map<AggregateKey, std::vector<Pair>> cells;
  std::set<AggregateKey> cells_a, cells_b;  // cells with an episode on that side
  for (const auto& [key, e] : index_a) {
    cells_a.insert(CellOf(*e, policy_label));
    const auto partner = index_b.find(key);
    if (partner == index_b.end()) {
      out.unpaired_a.push_back(e->id);
    } else {
      cells[CellOf(*e, policy_label)].push_back({e, partner->second});
    }
  }
  for (const auto& [key, e] : index_b) {
    cells_b.insert(CellOf(*e, policy_label));
    if (!index_a.count(key)) out.unpaired_b.push_back(e->id);
  }
  for (const AggregateKey& key : cells_a) {
    if (!cells.count(key)) out.only_in_a.push_back(key);
  }
  for (const AggregateKey& key : cells_b) {
    if (!cells.count(key)) out.only_in_b.push_back(key);
  }

  const metrics::MetricRegistry registry = metrics::MakeDefaultMetricRegistry();
  std::vector<const EpisodeRow*> scored_a, scored_b, paired_a, paired_b;
  for (const auto& [key, pairs] : cells) {
    CellComparison c;
    c.key = key;
    c.pairs = static_cast<int>(pairs.size());
    std::vector<Pair> scored;
    for (const Pair& p : pairs) {
      paired_a.push_back(p.a);
      paired_b.push_back(p.b);
      c.errors_a += p.a->status == EpisodeStatus::kError;
      c.errors_b += p.b->status == EpisodeStatus::kError;
      if (p.a->status == EpisodeStatus::kError || p.b->status == EpisodeStatus::kError) continue;
      if (!IsScoredForSuccess(p.a->status) || !IsScoredForSuccess(p.b->status)) {
        ++c.unscored;
        continue;
      }
      scored.push_back(p);
      scored_a.push_back(p.a);
      scored_b.push_back(p.b);
    }
    c.success = CompareSuccess(scored);
    for (const std::string& name : metric_names) c.metrics.push_back(CompareMetric(name, scored, registry));
    out.cells.push_back(std::move(c));
  }
  out.thresholds = CompareThresholds(BuildAggregates(SideRows(scored_a, policy_label)),
                                     BuildAggregates(SideRows(scored_b, policy_label)));
  out.leaderboard_a = BuildLeaderboard(SideRows(paired_a, policy_label));
  out.leaderboard_b = BuildLeaderboard(SideRows(paired_b, policy_label));
  return out;
}

}  // namespace locobench::reports
