#include "reports/results_model.h"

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
