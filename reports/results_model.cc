#include "reports/results_model.h"

#include <cstdio>

#include "metrics/falls.h"

namespace locobench::reports {

std::string_view ToString(EpisodeStatus status) {
  switch (status) {
    case EpisodeStatus::kCompleted: return "completed";
    case EpisodeStatus::kFell: return "fell";
    case EpisodeStatus::kLeftTerrain:
      return "left_terrain";
    case EpisodeStatus::kDiverged: return "diverged";
    case EpisodeStatus::kError: return "error";
  }
  return "error";
}

std::string Outcome(const EpisodeRow& row) {
  const auto metric = [&row](const char* name) -> std::optional<double> {
    const auto it = row.metrics.find(name);
    return it == row.metrics.end() ? std::nullopt : it->second.value;
  };
  const auto seconds = [](std::optional<double> t) {
    char text[32];
    std::snprintf(text, sizeof text, " at %.2f s", t.value_or(0.0));
    return t ? std::string(text) : std::string();
  };
  const std::string detail = row.message.empty() ? "" : ": " + row.message;
  switch (row.status) {
    case EpisodeStatus::kCompleted: {
      const std::optional<double> success = metric("success"), progress = metric("progress_ratio");
      if (!success) return "completed";
      if (*success > 0.5) return "completed, successful";
      char text[64];
      std::snprintf(text, sizeof text, " (progress %.2f)", progress.value_or(0.0));
      return std::string("completed, not successful") + (progress ? text : "");
    }
    case EpisodeStatus::kFell:
      return "fell" + seconds(metric("time_to_fall_s")) + detail;
    case EpisodeStatus::kLeftTerrain:
      return "left the terrain" + detail;
    case EpisodeStatus::kDiverged:
      return "diverged" + detail;
    case EpisodeStatus::kError:
      return "error" + detail;
  }
  return "error";
}

std::string ShortOutcome(const EpisodeRow& row) {
  const std::string outcome = Outcome(row);
  return outcome.substr(0, outcome.find(": "));
}

std::optional<EpisodeStatus> ParseEpisodeStatus(std::string_view text) {
  for (EpisodeStatus s : kEpisodeStatuses) {
    if (ToString(s) == text) return s;
  }
  return std::nullopt;
}

bool IsScoredForSuccess(EpisodeStatus status) {
  return status != EpisodeStatus::kError && status != EpisodeStatus::kLeftTerrain;
}

EpisodeStatus StatusFromTermination(metrics::Termination termination) {
  if (termination == metrics::Termination::kNone) return EpisodeStatus::kCompleted;
  if (metrics::IsFall(termination)) return EpisodeStatus::kFell;
  if (termination == metrics::Termination::kLeftTerrain) return EpisodeStatus::kLeftTerrain;
  if (termination == metrics::Termination::kDiverged) return EpisodeStatus::kDiverged;
  return EpisodeStatus::kError;
}

}  // namespace locobench::reports
