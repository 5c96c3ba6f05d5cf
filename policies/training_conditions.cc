#include "policies/training_conditions.h"

#include <algorithm>
#include <set>

#include "policies/gait_json.h"

namespace locobench::policies {
TrainingConditions ParseTrainingConditions(const JsonValue& training) {
  const JsonFields f(training.json(), training.file(), training.path(), {"gait", "command_ranges"});
  TrainingConditions out;
  if (const auto gait = f.Optional("gait")) {
    GaitCommand check;  // fields and ranges as a suite's gait
    ReadJsonObject(gait->json(), gait->file(), gait->path(), &check);
    out.gait = gait->json();
  }
  if (const auto ranges = f.Optional("command_ranges")) {
    const std::set<std::string> known(std::begin(kCommandRangeNames), std::end(kCommandRangeNames));
    const JsonFields r(ranges->json(), ranges->file(), ranges->path(), known);
    for (const std::string& name : known) {
      const auto v = r.Optional(name);
      if (!v) continue;
      const std::vector<double> lo_hi = v->Numbers(2, Range{-100.0, 100.0});
      if (lo_hi[0] > lo_hi[1]) v->Fail("must be [low, high] with low <= high");
      out.command_ranges[name] = {lo_hi[0], lo_hi[1]};
    }
  }
  return out;
}

nlohmann::json TrainingConditionsToJson(const TrainingConditions& conditions) {
  nlohmann::json j{{"gait", conditions.gait}, {"command_ranges", nlohmann::json::object()}};
  for (const auto& [name, range] : conditions.command_ranges) j["command_ranges"][name] = {range[0], range[1]};
  return j;
}

GaitCommand PackageGait(const TrainingConditions& conditions) {
  GaitCommand gait;
  ReadJsonObject(conditions.gait, "policy.json", "training.gait", &gait);
  return gait;
}

namespace {

// Appends "NAME VALUE[where] outside the trained [lo, hi]" once when the range exists and VALUE lies outside it.
void CheckRange(const TrainingConditions& conditions, const std::string& name, double value, const std::string& where,
                std::vector<std::string>* out) {
  const auto it = conditions.command_ranges.find(name);
  if (it == conditions.command_ranges.end()) return;
  // A tolerance for values written with fewer digits than the ranges (0.1 against 0.1000000001).
  if (value >= it->second[0] - 1e-9 && value <= it->second[1] + 1e-9) return;
  const std::string message = name + " " + FormatNumber(value) + where + " outside the trained [" +
                              FormatNumber(it->second[0]) + ", " + FormatNumber(it->second[1]) + "]";
  if (std::find(out->begin(), out->end(), message) == out->end()) out->push_back(message);
}

}  // namespace

std::vector<std::string> OutsideTrainedRanges(const TrainingConditions& conditions, const GaitCommand& gait) {
  std::vector<std::string> out;
  CheckRange(conditions, "frequency_hz", gait.frequency_hz, "", &out);
  CheckRange(conditions, "stance_ratio", gait.stance_ratio, "", &out);
  CheckRange(conditions, "swing_height_m", gait.swing_height_m, "", &out);
  return out;
}

std::vector<std::string> OutsideTrainedRanges(const TrainingConditions& conditions,
                                              const std::vector<CommandSegment>& schedule) {
  std::vector<std::string> out;
  for (const CommandSegment& s : schedule) {
    const std::string at = s.start_s > 0.0 ? " (from " + FormatNumber(s.start_s) + " s)" : "";
    CheckRange(conditions, "vx_mps", s.command.vx_mps, at, &out);
    CheckRange(conditions, "vy_mps", s.command.vy_mps, at, &out);
    if (!s.heading_rad) CheckRange(conditions, "yaw_rate_radps", s.command.yaw_rate_radps, at, &out);
  }
  return out;
}

}  // namespace locobench::policies
