// Hand-made episode rows for the comparison and gate tests: every value chosen so that the paired statistics can be
// worked out by hand (the tests write the arithmetic next to their assertions).
#pragma once

#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "reports/results_model.h"

namespace locobench::reports::testing {

struct EpisodeSketch {
  std::string policy = "builtin:trot";
  std::string terrain = "flat";
  double difficulty = 0.0;
  std::uint64_t seed = 0;
  bool success = true;
  EpisodeStatus status = EpisodeStatus::kCompleted;  // a failure without another status falls
  std::map<std::string, double> metrics{};
};

// An episode row as the runner writes it, id "go1/POLICY/TERRAIN@D/forward/seedS".
inline EpisodeRow MakeEpisode(const EpisodeSketch& s) {
  EpisodeRow e;
  char difficulty[32];
  std::snprintf(difficulty, sizeof difficulty, "%g", s.difficulty);
  e.id = "go1/" + s.policy + "/" + s.terrain + "@" + difficulty + "/forward/seed" + std::to_string(s.seed);
  e.robot = "go1";
  e.policy = s.policy;
  e.terrain_type = s.terrain;
  e.difficulty = s.difficulty;
  e.command = Command{"forward", {{0.0, {0.5, 0.0, 0.0}}}};
  e.seed = s.seed;
  e.status = s.status;
  if (s.status == EpisodeStatus::kCompleted && !s.success) e.status = EpisodeStatus::kFell;
  if (e.status != EpisodeStatus::kError) {
    e.metrics["success"] = metrics::MetricValue::Of(s.success ? 1.0 : 0.0);
    e.metrics["fell"] = metrics::MetricValue::Of(e.status == EpisodeStatus::kFell ? 1.0 : 0.0);
    for (const auto& [name, value] : s.metrics) e.metrics[name] = metrics::MetricValue::Of(value);
  }
  return e;
}

// `n` seeds (0 … n−1) of one cell; the first `failures` fail.
inline std::vector<EpisodeRow> MakeCell(int n, int failures, const std::string& policy = "builtin:trot",
                                        double difficulty = 0.0, const std::string& terrain = "flat") {
  std::vector<EpisodeRow> rows;
  for (int s = 0; s < n; ++s) {
    EpisodeSketch sketch;
    sketch.policy = policy;
    sketch.terrain = terrain;
    sketch.difficulty = difficulty;
    sketch.seed = static_cast<std::uint64_t>(s);
    sketch.success = s >= failures;
    rows.push_back(MakeEpisode(sketch));
  }
  return rows;
}

inline void Append(std::vector<EpisodeRow>* to, const std::vector<EpisodeRow>& rows) {
  to->insert(to->end(), rows.begin(), rows.end());
}

// A stairs sweep over difficulties 0, 0.5, 1 with 10 seeds each and the given failures per difficulty.
inline std::vector<EpisodeRow> MakeSweep(const std::vector<int>& failures, const std::string& policy = "builtin:trot") {
  std::vector<EpisodeRow> rows;
  const double difficulties[] = {0.0, 0.5, 1.0};
  for (size_t k = 0; k < failures.size(); ++k)
    Append(&rows, MakeCell(10, failures[k], policy, difficulties[k], "stairs"));
  return rows;
}

// MakeSweep's rows as a sweep of `parameter` at difficulty 0: difficulty d becomes the value `value_of(d)`, and the
// id names the point as the runner does (".../stairs@0/friction=0.5/forward/seed3").
template <class ValueOf>
std::vector<EpisodeRow> AsSweep(std::vector<EpisodeRow> rows, const std::string& parameter, ValueOf value_of) {
  for (EpisodeRow& e : rows) {
    char value[32];
    std::snprintf(value, sizeof value, "%g", value_of(e.difficulty));
    e.sweep = {parameter, value_of(e.difficulty)};
    e.difficulty = 0.0;
    e.id = "go1/" + e.policy + "/" + e.terrain_type + "@0/" + parameter + "=" + value + "/forward/seed" +
           std::to_string(e.seed);
  }
  return rows;
}

}  // namespace locobench::reports::testing
