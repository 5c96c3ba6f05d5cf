// The split of a suite into shards: a partition of its episodes for every N, balanced by expected cost, terrains kept
// whole, the same on every call; and the suite hash that tells shards of one suite from another's.
#include "bench/shard.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <tuple>

#include "bench/suite.h"
#include "common/error.h"
#include "small_suite.h"

namespace locobench::bench {
namespace {

Suite ShippedSuite(const std::string& name) { return LoadSuite(std::string(LOCOBENCH_SOURCE_DIR) + "/suites/" + name); }

class ShardSplitTest : public ::testing::TestWithParam<const char*> {};

TEST_P(ShardSplitTest, IsAPartitionBalancedByCostForOneToSevenShards) {
  const Suite suite = ShippedSuite(GetParam());
  const std::vector<EpisodeSpec> episodes = ExpandSuite(suite);
  for (int n = 1; n <= 7; ++n) {
    const std::vector<int> shard_of = AssignShards(suite, episodes, n);
    ASSERT_EQ(shard_of.size(), episodes.size());
    std::vector<double> load(n, 0.0);
    std::vector<std::set<std::string>> ids(n);
    for (size_t i = 0; i < episodes.size(); ++i) {
      ASSERT_GE(shard_of[i], 1) << episodes[i].id;
      ASSERT_LE(shard_of[i], n) << episodes[i].id;
      // Exactly one shard: the id lands in one set, and ids are unique in the suite.
      EXPECT_TRUE(ids[shard_of[i] - 1].insert(episodes[i].id).second) << episodes[i].id;
      load[shard_of[i] - 1] += ExpectedEpisodeCost(suite, episodes[i]);
    }
    size_t total = 0;
    for (const auto& shard : ids) total += shard.size();
    EXPECT_EQ(total, episodes.size()) << "N = " << n;
    for (int s = 0; s < n; ++s) EXPECT_FALSE(ids[s].empty()) << "shard " << s + 1 << " of " << n;

    // A terrain group stays whole unless it alone exceeds a shard's share (smoke's rough groups at N = 7), and is
    // then cut into as few pieces as fit; list scheduling leaves no shard more than one unit's cost above another.
    std::map<std::tuple<size_t, double, std::uint64_t>, std::set<int>> shards_of_terrain;
    std::map<std::tuple<size_t, double, std::uint64_t>, double> group_cost;
    for (size_t i = 0; i < episodes.size(); ++i) {
      if (IsPlainFlat(suite.terrains[episodes[i].terrain])) continue;
      const auto key = std::make_tuple(episodes[i].terrain, episodes[i].difficulty, episodes[i].seed);
      shards_of_terrain[key].insert(shard_of[i]);
      group_cost[key] += ExpectedEpisodeCost(suite, episodes[i]);
    }
    double total_cost = 0.0;
    for (double l : load) total_cost += l;
    const double share = total_cost / n;
    double largest_unit = 0.0;
    for (const auto& [key, shards] : shards_of_terrain) {
      const size_t pieces = group_cost[key] <= share ? 1 : static_cast<size_t>(std::ceil(group_cost[key] / share));
      EXPECT_EQ(shards.size(), pieces) << "terrain " << std::get<0>(key) << " cut in too many pieces, N = " << n;
      largest_unit = std::max(largest_unit, group_cost[key] / pieces);
    }
    const auto [min_load, max_load] = std::minmax_element(load.begin(), load.end());
    EXPECT_LE(*max_load - *min_load, largest_unit + 1e-9) << "N = " << n;

    EXPECT_EQ(AssignShards(suite, episodes, n), shard_of) << "the split must be a pure function";
  }
}

INSTANTIATE_TEST_SUITE_P(ShippedSuites, ShardSplitTest, ::testing::Values("smoke.json", "nightly.json"));

TEST(ShardTest, MoreShardsThanTerrainsCutsTheGroupsButStillPartitions) {
  // 6 episodes (2 policies x 3 commands) on one rough terrain over 4 shards: the group is cut into 4 pieces.
  nlohmann::json doc = testing::SmallSuite();
  doc["terrains"] = {{{"type", "random_uniform"}, {"difficulties", {0.3}}}};
  doc["commands"] = {
      {{"name", "a"}, {"vx_mps", 0.1}}, {{"name", "b"}, {"vx_mps", 0.2}}, {{"name", "c"}, {"vx_mps", 0.3}}};
  doc["seeds"] = {1};
  const Suite suite = ParseSuite(doc, "suite.json");
  const auto episodes = ExpandSuite(suite);
  ASSERT_EQ(episodes.size(), 6u);
  const std::vector<int> shard_of = AssignShards(suite, episodes, 4);
  std::map<int, int> sizes;
  for (int s : shard_of) ++sizes[s];
  EXPECT_EQ(sizes, (std::map<int, int>{{1, 2}, {2, 2}, {3, 1}, {4, 1}}));
}

TEST(ShardTest, HeightfieldEpisodesAreExpectedToCostMore) {
  const Suite suite = ShippedSuite("smoke.json");
  std::map<std::string, double> cost;
  for (const EpisodeSpec& e : ExpandSuite(suite)) cost[suite.terrains[e.terrain].label] = ExpectedEpisodeCost(suite, e);
  EXPECT_DOUBLE_EQ(cost.at("flat"), 20.0);            // 20 s on the plane
  EXPECT_DOUBLE_EQ(cost.at("stairs_18cm"), 20.0);     // exact stairs cost what the plane does
  EXPECT_DOUBLE_EQ(cost.at("random_uniform"), 34.0);  // a heightfield: 1.7 times
}

TEST(ShardTest, ParsesIOfNAndNamesTheFlagOnBadInput) {
  const ShardSelection s = ParseShardSelection("2/5", "--shard");
  EXPECT_EQ(s.index, 2);
  EXPECT_EQ(s.count, 5);
  for (const char* bad : {"0/3", "4/3", "1/0", "3", "a/3", "1/3x", "/3", "-1/3", ""}) {
    try {
      ParseShardSelection(bad, "--shard");
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const InputError& error) {
      EXPECT_EQ(std::string(error.what()),
                std::string("--shard: must be I/N with 1 <= I <= N (shard I of N), got '") + bad + "'");
    }
  }
}

TEST(ShardTest, SuiteHashChangesWithAnyResolvedSetting) {
  const Suite a = ParseSuite(testing::SmallSuite(), "a.json");
  const Suite same = ParseSuite(testing::SmallSuite(), "elsewhere/a.json");
  EXPECT_EQ(SuiteHash(a), SuiteHash(same));
  EXPECT_EQ(SuiteHash(a).size(), 16u);
  nlohmann::json edited = testing::SmallSuite();
  edited["physics"] = {{"solver_iterations", 20}};
  EXPECT_NE(SuiteHash(a), SuiteHash(ParseSuite(edited, "a.json")));
}

}  // namespace
}  // namespace locobench::bench
