#include "train/terrain_curriculum.h"

#include <algorithm>
#include <cmath>

#include "common/error.h"

namespace locobench::train {

double LevelDifficulty(int level, const CurriculumConfig& config) {
  return static_cast<double>(level) / static_cast<double>(config.levels);
}

std::vector<int> AssignColumns(const std::vector<double>& weights, int environments) {
  LOCO_DEMAND(!weights.empty(), "a curriculum needs at least one terrain");
  double total = 0.0;
  for (double w : weights) total += w;
  std::vector<int> column(static_cast<size_t>(environments), static_cast<int>(weights.size()) - 1);
  double cumulative = 0.0;
  int e = 0;
  for (size_t k = 0; k < weights.size(); ++k) {
    cumulative += weights[k];
    const int end = static_cast<int>(std::lround(environments * cumulative / total));
    for (; e < end && e < environments; ++e) column[static_cast<size_t>(e)] = static_cast<int>(k);
  }
  return column;
}

std::vector<int> InitialLevels(int environments, const CurriculumConfig& config, Rng* rng) {
  std::vector<int> levels(static_cast<size_t>(environments));
  const int top = std::min(config.initial_max_level, config.levels - 1);
  for (int& level : levels) level = static_cast<int>(rng->UniformInt(0, top));
  return levels;
}

int NextLevel(int level, const EpisodeDistance& episode, const CurriculumConfig& config, Rng* rng) {
  const bool up = episode.left_tile || episode.walked_m > 0.5 * episode.tile_m;
  const bool down = !up && episode.walked_m < 0.5 * episode.commanded_m;
  const int next = level + (up ? 1 : 0) - (down ? 1 : 0);
  if (next >= config.levels) return static_cast<int>(rng->UniformInt(0, config.levels - 1));
  return std::max(0, next);
}

std::vector<double> MeanLevelPerColumn(const std::vector<int>& column, const std::vector<int>& level, int columns) {
  LOCO_DEMAND(column.size() == level.size(), "one column and one level per environment");
  std::vector<double> sum(static_cast<size_t>(columns), 0.0), count(static_cast<size_t>(columns), 0.0);
  for (size_t e = 0; e < column.size(); ++e) {
    sum[static_cast<size_t>(column[e])] += level[e];
    count[static_cast<size_t>(column[e])] += 1.0;
  }
  for (size_t k = 0; k < sum.size(); ++k) sum[k] = count[k] > 0.0 ? sum[k] / count[k] : std::nan("");
  return sum;
}

}  // namespace locobench::train
