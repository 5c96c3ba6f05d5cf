// Shared by the terrain tests: generate a type at a difficulty and measure it.
#pragma once

#include <gtest/gtest.h>

#include <map>
#include <string>

#include "terrains/terrain_registry.h"
#include "terrains/terrain_stats.h"

namespace locobench::terrains::testing {

inline constexpr double kDifficulties[] = {0.0, 0.25, 0.5, 0.75, 1.0};
inline constexpr double kQuantum_m = 0.005;

struct Measured {
  Heightfield heightfield;
  TerrainStatistics statistics;
  double Stat(const std::string& name) const {
    const auto value = FindStatistic(statistics, name);
    EXPECT_TRUE(value.has_value()) << "no statistic " << name;
    return value.value_or(-1e9);
  }
};

inline Measured Measure(const std::string& type, double difficulty, std::uint64_t seed = 1,
                        std::map<std::string, double> params = {}) {
  TerrainSpec spec;
  spec.type = type;
  spec.difficulty = difficulty;
  spec.params = std::move(params);
  Heightfield hf = MakeTerrain(spec, seed);
  TerrainStatistics stats = MeasureTerrain(hf, ResolveTerrain(spec));
  return {std::move(hf), std::move(stats)};
}

}  // namespace locobench::terrains::testing
