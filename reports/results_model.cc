#include "reports/results_model.h"

#include "metrics/falls.h"

namespace locobench::reports {

std::string_view ToString(EpisodeStatus status) {
  switch (status) {
    case EpisodeStatus::kCompleted: return "completed";
    case EpisodeStatus::kFell: return "fell";
    case EpisodeStatus::kDiverged: return "diverged";
    case EpisodeStatus::kError: return "error";
  }
  return "error";
}

std::optional<EpisodeStatus> ParseEpisodeStatus(std::string_view text) {
  for (EpisodeStatus s : {EpisodeStatus::kCompleted, EpisodeStatus::kFell, EpisodeStatus::kDiverged,
                          EpisodeStatus::kError}) {
    if (ToString(s) == text) return s;
  }
  return std::nullopt;
}

EpisodeStatus StatusFromTermination(metrics::Termination termination) {
  if (termination == metrics::Termination::kNone) return EpisodeStatus::kCompleted;
  if (metrics::IsFall(termination)) return EpisodeStatus::kFell;
  if (termination == metrics::Termination::kDiverged) return EpisodeStatus::kDiverged;
  return EpisodeStatus::kError;
}

}  // namespace locobench::reports
