#include "bench/shard.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <map>
#include <numeric>
#include <tuple>

#include "common/error.h"
#include "common/random.h"

namespace locobench::bench {
namespace {

constexpr double kHeightfieldCostFactor = 1.7;

// A run of episodes that go to one shard together, in ExpandSuite order.
struct Unit {
  std::vector<size_t> episodes;
  double cost = 0.0;
};

// Episodes grouped by the terrain they share; on the plain flat plane nothing is shared and each is its own unit.
std::vector<Unit> TerrainUnits(const Suite& suite, const std::vector<EpisodeSpec>& episodes) {
  std::vector<Unit> units;
  std::map<TerrainKey, size_t> unit_of_terrain;
  for (size_t i = 0; i < episodes.size(); ++i) {
    const EpisodeSpec& e = episodes[i];
    size_t u = units.size();
    if (!IsPlainFlat(suite.terrains[e.terrain])) {
      u = unit_of_terrain.try_emplace(TerrainKeyOf(e), units.size()).first->second;
    }
    if (u == units.size()) units.emplace_back();
    units[u].episodes.push_back(i);
    units[u].cost += ExpectedEpisodeCost(suite, e);
  }
  return units;
}

}  // namespace

ShardSelection ParseShardSelection(const std::string& text, const std::string& field) {
  ShardSelection shard;
  const size_t slash = text.find('/');
  auto parse = [&](std::string_view part, int* value) {
    const auto [end, error] = std::from_chars(part.data(), part.data() + part.size(), *value);
    return error == std::errc() && end == part.data() + part.size() && !part.empty();
  };
  const std::string_view all(text);
  if (slash == std::string::npos || !parse(all.substr(0, slash), &shard.index) ||
      !parse(all.substr(slash + 1), &shard.count) || shard.count < 1 || shard.index < 1 || shard.index > shard.count) {
    throw InputError(field, "", "must be I/N with 1 <= I <= N (shard I of N), got '" + text + "'");
  }
  return shard;
}

double ExpectedEpisodeCost(const Suite& suite, const EpisodeSpec& episode) {
  const TerrainEntry& entry = suite.terrains[episode.terrain];
  bool heightfield = false;
  if (!IsPlainFlat(entry)) {
    heightfield = terrains::ResolveTerrain(EpisodeTerrainSpec(suite, episode)).ground == "heightfield";
  }
  return suite.episode_length_s * (heightfield ? kHeightfieldCostFactor : 1.0);
}

std::vector<int> AssignShards(const Suite& suite, const std::vector<EpisodeSpec>& episodes, int count) {
  LOCO_DEMAND(count >= 1, "a split needs at least one shard");
  std::vector<Unit> groups = TerrainUnits(suite, episodes);
  const double total =
      std::accumulate(groups.begin(), groups.end(), 0.0, [](double sum, const Unit& u) { return sum + u.cost; });
  const double share = total / count;
  // A group worth more than a shard's share is cut into that many consecutive pieces of near-equal size.
  std::vector<Unit> units;
  for (Unit& group : groups) {
    const double shares = group.cost / share;
    const size_t pieces =
        shares > 1.0 + 1e-9 ? std::min(group.episodes.size(), static_cast<size_t>(std::ceil(shares - 1e-9))) : 1;
    const double cost_per_episode = group.cost / group.episodes.size();
    for (size_t k = 0; k < pieces; ++k) {
      Unit piece;
      const size_t begin = group.episodes.size() * k / pieces, end = group.episodes.size() * (k + 1) / pieces;
      piece.episodes.assign(group.episodes.begin() + begin, group.episodes.begin() + end);
      piece.cost = cost_per_episode * piece.episodes.size();
      units.push_back(std::move(piece));
    }
  }
  // Largest first; ties in suite order. Each to the least loaded shard, ties to the lowest index.
  std::stable_sort(units.begin(), units.end(), [](const Unit& a, const Unit& b) { return a.cost > b.cost; });
  std::vector<double> load(count, 0.0);
  std::vector<int> shard_of(episodes.size(), 0);
  for (const Unit& unit : units) {
    const int s = static_cast<int>(std::min_element(load.begin(), load.end()) - load.begin());
    load[s] += unit.cost;
    for (size_t i : unit.episodes) shard_of[i] = s + 1;
  }
  return shard_of;
}

std::string SuiteHash(const Suite& suite) {
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(HashName(suite.resolved.dump())));
  return text;
}

}  // namespace locobench::bench
