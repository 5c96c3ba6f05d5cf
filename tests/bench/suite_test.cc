// A suite file: ParseSuite's checks (every error names the file and the field), the tile-reach warning, and the
// expansion into episodes with stable ids and paired seeds.
#include "bench/suite.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <iterator>
#include <fstream>

#include "common/error.h"
#include "common/json_fields.h"
#include "small_suite.h"

namespace locobench::bench {
namespace {

using nlohmann::json;
using testing::SmallSuite;

std::string SuiteError(const json& doc) {
  try {
    ParseSuite(doc, "suite.json");
  } catch (const InputError& error) {
    return error.what();
  }
  return "(no error)";
}

TEST(SuiteTest, ErrorsNameTheFieldPath) {
  json bad = SmallSuite();
  bad["terrains"][1]["difficulties"][1] = 1.5;
  EXPECT_EQ(SuiteError(bad), "suite.json: terrains[1].difficulties[1]: must be in [0, 1], got 1.5");

  bad = SmallSuite();
  bad["episode_lenght_s"] = 3;
  EXPECT_EQ(SuiteError(bad).rfind("suite.json: episode_lenght_s: unknown field (known: commands, description,", 0), 0u);

  bad = SmallSuite();
  bad.erase("robots");
  EXPECT_EQ(SuiteError(bad), "suite.json: robots: is required");

  bad = SmallSuite();
  bad["policies"][0] = "builtin:gallop";
  EXPECT_NE(SuiteError(bad).find("policies[0]: unknown built-in policy 'builtin:gallop'"), std::string::npos);

  bad = SmallSuite();
  bad["terrains"][0] = {{"type", "stairz"}};
  EXPECT_NE(SuiteError(bad).find("terrains[0].type: unknown terrain type 'stairz'"), std::string::npos);

  bad = SmallSuite();
  bad["commands"][0] = {{"name", "s"}, {"segments", {{{"start_s", 0}}, {{"start_s", 0}, {"vx_mps", 1}}}}};
  EXPECT_EQ(SuiteError(bad), "suite.json: commands[0].segments[1].start_s: must be later than the segment before");

  bad = SmallSuite();
  bad["plots"] = {"velocity", "map"};
  EXPECT_EQ(SuiteError(bad), "suite.json: plots[1]: must be \"velocity\", \"feet\" or \"terrain\"");
  bad = SmallSuite();
  bad["trace_rate_hz"] = -5;
  EXPECT_NE(SuiteError(bad).find("suite.json: trace_rate_hz: "), std::string::npos) << SuiteError(bad);

  bad = SmallSuite();
  bad["randomisation"]["friction"] = {1.2, 0.5};
  EXPECT_EQ(SuiteError(bad), "suite.json: randomisation.friction: must be [min, max] with min ≤ max");
}

// Tiles fit the commands: a default-sized tile grows, a set size that is too small is refused naming the field; flat
// ground (a plane) and directional tiles (laid out along their goal) are left alone.
TEST(SuiteTest, TilesFitTheCommandsOrTheSuiteIsRefused) {
  json doc = SmallSuite();  // 2 s at 0.4 m/s: 0.8 m, well inside the default 24 × 8 m tile
  Suite suite = ParseSuite(doc, "suite.json");
  EXPECT_EQ(suite.terrains[1].spec.length_m, 24.0);
  EXPECT_EQ(suite.terrains[1].spec.width_m, 8.0);

  doc["episode_length_s"] = 10;
  doc["commands"].push_back(
      {{"name", "schedule"},
       {"segments", {{{"start_s", 0}, {"vx_mps", 0.3}}, {{"start_s", 5}, {"vx_mps", 0.6}, {"vy_mps", 0.8}}}}});
  doc["terrains"].push_back({{"type", "stairs_straight"}});
  // The schedule goes 0.3 · 5 + 1.0 · 5 = 6.5 m; 2 · (6.5 + 0.5) = 14 m fits it.
  suite = ParseSuite(doc, "suite.json");
  EXPECT_EQ(suite.terrains[1].spec.length_m, 24.0);  // the default is longer already
  EXPECT_EQ(suite.terrains[1].spec.width_m, 14.0);
  EXPECT_EQ(suite.resolved["terrains"][1]["width_m"], 14.0);
  EXPECT_EQ(suite.terrains[2].spec.width_m, 0.0);  // stairs_straight: its own layout

  doc["terrains"][1]["width_m"] = 13;
  EXPECT_EQ(SuiteError(doc),
            "suite.json: terrains[1].width_m: 13 m is too small: command 'schedule' can carry the base 6.5 m from the "
            "spawn in 10 s, so the tile needs at least 14 m (2 × (reach + 0.5 m body + spawn noise)); leave it out "
            "for a tile that fits, or shorten the episode");
  doc["terrains"][1]["width_m"] = 14;
  EXPECT_EQ(ParseSuite(doc, "suite.json").terrains[1].spec.width_m, 14.0);
}

TEST(SuiteTest, ExpandsTheCrossProductWithStableIdsAndPairedSeeds) {
  const Suite suite = ParseSuite(SmallSuite(), "suite.json");
  const auto episodes = ExpandSuite(suite);
  ASSERT_EQ(episodes.size(), 1u * 2u * 3u * 1u * 2u);
  EXPECT_EQ(episodes[0].id, "go1/builtin:stand/flat@0/forward/seed3");
  // The same terrain, difficulty, command and seed give both policies the same episode seed.
  EXPECT_EQ(episodes[0].episode_seed, episodes[6].episode_seed);
  EXPECT_NE(episodes[0].episode_seed, episodes[1].episode_seed);
  EXPECT_TRUE(episodes[0].keep_trace);
  EXPECT_FALSE(episodes[1].keep_trace);
}

TEST(SuiteTest, APolicyMayBeLimitedToSomeRobots) {
  json doc = SmallSuite();
  doc["robots"] = {"go1", "ask1"};
  doc["policies"] = {"builtin:stand", {{"name", "builtin:trot"}, {"robots", {"ask1"}}}};
  const Suite suite = ParseSuite(doc, "suite.json");
  const auto episodes = ExpandSuite(suite);
  // stand on both robots, trot on ask1 only: 3 of the 4 robot × policy pairs, 6 episodes each.
  ASSERT_EQ(episodes.size(), 3u * 6u);
  for (const EpisodeSpec& e : episodes) {
    EXPECT_FALSE(suite.robots[e.robot] == "go1" && suite.policies[e.policy].name == "builtin:trot") << e.id;
  }
  doc["policies"][1]["robots"] = {"a1"};
  EXPECT_EQ(SuiteError(doc), "suite.json: policies[1].robots[0]: 'a1' is not one of the suite's robots");
}

TEST(SuiteTest, RepeatedNamesAndSeedsAreErrors) {
  json bad = SmallSuite();
  bad["seeds"] = {1, 2, 1};
  EXPECT_EQ(SuiteError(bad), "suite.json: seeds[2]: repeats seed 1");
  bad = SmallSuite();
  bad["policies"] = {"builtin:trot", {{"name", "builtin:trot"}, {"params", {{"swing_height_m", 0.12}}}}};
  EXPECT_NE(SuiteError(bad).find("policies[1]: 'builtin:trot' is listed twice"), std::string::npos);
  bad["policies"][1]["label"] = "trot_high_swing";
  EXPECT_EQ(SuiteError(bad), "(no error)");
  bad = SmallSuite();
  bad["robots"] = {"go1", "go1"};
  EXPECT_EQ(SuiteError(bad),
            "suite.json: robots[1]: 'go1' is listed twice (robots given by path are named by their folder or URDF "
            "file)");
}

// Wrong types anywhere are input errors naming the field, never a raw JSON exception (exit 3).
TEST(SuiteTest, WrongTypesAreInputErrors) {
  json bad = SmallSuite();
  bad["gait"] = {{"phase_offsets", {"a", 0, 0}}};
  EXPECT_EQ(SuiteError(bad), "suite.json: gait.phase_offsets[0]: must be a number, got string");
  bad = SmallSuite();
  bad["gait"] = {{"phase_offsets", {0.5, 0}}};
  EXPECT_EQ(SuiteError(bad), "suite.json: gait.phase_offsets: must have 3 elements, got 2");
  bad = SmallSuite();
  bad["physics"] = {{"decimation", 4.5}};
  EXPECT_EQ(SuiteError(bad), "suite.json: physics.decimation: must be an integer, got 4.5");
  bad = SmallSuite();
  bad["initial"] = {{"random_yaw", "yes"}};
  EXPECT_EQ(SuiteError(bad), "suite.json: initial.random_yaw: must be true or false, got string");
  bad = SmallSuite();
  bad["randomisation"]["push"] = {{"interval", 3}};
  EXPECT_EQ(SuiteError(bad).rfind("suite.json: randomisation.push.interval: unknown field (known: interval_s,", 0), 0u);
  // Numbers beyond a double are refused by the parser, with the file and the field named (issue 16: exit 3).
  try {
    ParseJson(R"({"episode_length_s": 1e400})", "suite.json");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "suite.json: episode_length_s: not valid JSON: [json.exception.out_of_range.406] "
              "number overflow parsing '1e400'");
  }
  try {
    ParseJson(R"({"terrains": [{"type": "flat"}, {"difficulties": [0.1, -1e400]}]})", "suite.json");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "terrains[1].difficulties[1]") << e.what();
  }
}

// Memory budgets checked when the suite is read (issue 16): a 400 × 400 m tile at 0.01 m allocated 23 GB and was
// killed; a suite of 10⁹ episodes grew to 2 GB before bad_alloc. Both are refused at once, naming the field.
TEST(SuiteTest, TilesAndEpisodeCountsBeyondTheirLimitsAreRefused) {
  json bad = SmallSuite();
  bad["terrains"][1]["length_m"] = 400;
  bad["terrains"][1]["width_m"] = 400;
  bad["terrains"][1]["cell_size_m"] = 0.01;
  EXPECT_EQ(SuiteError(bad),
            "suite.json: terrains[1].cell_size_m: 400 × 400 m at 0.01 m cells is 1600080001 height samples; the "
            "limit is 16777216 (about 250 MB): use larger cells or a smaller tile");
  // A default-sized tile grown to fit a fast, long command is checked after growing.
  bad = SmallSuite();
  bad["episode_length_s"] = 300;
  bad["commands"][0]["vx_mps"] = 1.0;
  EXPECT_EQ(SuiteError(bad),
            "suite.json: terrains[1].length_m: 601 × 601 m at 0.1 m cells is 36132121 height samples; "
            "the limit is 16777216 (about 250 MB): use larger cells or a smaller tile");

  bad = SmallSuite();  // 2 policies × 3 terrain levels × 1000 commands × 10⁶ seeds = 6·10⁹
  bad["seeds"] = 1000000;
  bad["commands"] = json::array();
  for (int i = 0; i < 1000; ++i) bad["commands"].push_back({{"name", "c" + std::to_string(i)}, {"vx_mps", 0.1}});
  EXPECT_EQ(SuiteError(bad),
            "suite.json: seeds: the suite expands to 6e+09 episodes (2 robot-policy pairs × 3 terrain levels × 1 "
            "sweep points × 1000 commands × 1000000 seeds); the limit is 1000000 per suite: split it into several "
            "suites");
  bad["seeds"] = 100;  // 600,000 episodes: within the limit
  EXPECT_EQ(SuiteError(bad), "(no error)");
}

// A long list of seeds is checked for repeats in n log n (the pairwise check took minutes for 10⁵ seeds).
TEST(SuiteTest, LongSeedListsAreCheckedForRepeats) {
  json doc = SmallSuite();
  doc["seeds"] = json::array();
  for (int i = 0; i < 100000; ++i) doc["seeds"].push_back(i);
  doc["seeds"].push_back(99999);
  EXPECT_EQ(SuiteError(doc), "suite.json: seeds[100000]: repeats seed 99999");
}

// A built-in policy's params are its own fields, checked when the suite is read.
TEST(SuiteTest, BuiltinParamsAreCheckedWhenTheSuiteIsRead) {
  json doc = SmallSuite();
  doc["policies"] = {{{"name", "builtin:trot"}, {"params", {{"control_rate_hz", 50}}}}};
  EXPECT_EQ(SuiteError(doc), "(no error)");
  doc["policies"][0]["params"] = {{"control_rate", 50}};
  EXPECT_EQ(SuiteError(doc).rfind("suite.json: policies[0].params.control_rate: unknown field (known: ", 0), 0u);
  doc["policies"][0]["params"] = {{"stance_ratio", 1.5}};
  EXPECT_EQ(SuiteError(doc), "suite.json: policies[0].params.stance_ratio: must be in [0.05, 0.95], got 1.5");
  doc["policies"][0] = {{"name", "playground-go1"}, {"params", {{"x", 1}}}};
  EXPECT_EQ(SuiteError(doc).rfind("suite.json: policies[0].params: only built-in policies take params", 0), 0u);
}

TEST(SuiteTest, SeedsMayBeACount) {
  json doc = SmallSuite();
  doc["seeds"] = 3;
  EXPECT_EQ(ParseSuite(doc, "suite.json").seeds, (std::vector<std::uint64_t>{0, 1, 2}));
  doc["seeds"] = 0;
  EXPECT_EQ(SuiteError(doc), "suite.json: seeds: must be an integer in [1, 1e+06], got 0");
}

// "plots" is a list of figures, or an object with the figures and the foot plot's window.
TEST(SuiteTest, PlotsMayGiveTheFootPlotWindow) {
  json doc = SmallSuite();
  doc["plots"] = {{"figures", {"feet"}}, {"window_s", {2.0, 4.5}}};
  const Suite suite = ParseSuite(doc, "suite.json");
  EXPECT_FALSE(suite.artifacts.velocity_plot);
  EXPECT_TRUE(suite.artifacts.foot_plot);
  EXPECT_FALSE(suite.artifacts.terrain_plot);
  ASSERT_TRUE(suite.artifacts.foot_plot_window_s.has_value());
  EXPECT_EQ(*suite.artifacts.foot_plot_window_s, (std::pair{2.0, 4.5}));
  EXPECT_EQ(suite.resolved["plots"], doc["plots"]);
  // Without figures, every figure; without a window, the default one.
  doc["plots"] = {{"window_s", {1.0, 2.0}}};
  EXPECT_TRUE(ParseSuite(doc, "suite.json").artifacts.velocity_plot);
  EXPECT_FALSE(ParseSuite(SmallSuite(), "suite.json").artifacts.foot_plot_window_s.has_value());
  doc["plots"] = {{"window_s", {3.0, 2.0}}};
  EXPECT_EQ(SuiteError(doc), "suite.json: plots.window_s: must be [start, end] with end > start");
  doc["plots"] = {{"figures", {"feet", "map"}}};
  EXPECT_EQ(SuiteError(doc), "suite.json: plots.figures[1]: must be \"velocity\", \"feet\" or \"terrain\"");
  doc["plots"] = {{"window", {1.0, 2.0}}};
  EXPECT_EQ(SuiteError(doc).rfind("suite.json: plots.window: unknown field", 0), 0u) << SuiteError(doc);
}

// Every shipped suite gives each seed its own episode: a seeded noise source in every cell (joint noise on the initial
// pose, a random spawn or yaw, or domain randomisation), so that no cell counts one trajectory n times (the run
// would warn: reports::IdenticalSeedsWarning).
TEST(SuiteTest, EveryShippedSuiteHasASeededNoiseSource) {
  namespace fs = std::filesystem;
  int suites = 0;
  for (const fs::directory_entry& entry : fs::directory_iterator(fs::path(LOCOBENCH_SOURCE_DIR) / "suites")) {
    if (entry.path().extension() != ".json") continue;
    const Suite suite = LoadSuite(entry.path().string());
    const episodes::Randomisation& d = suite.randomisation;
    const bool randomised = d.friction_max > d.friction_min || d.added_base_mass_max_kg > d.added_base_mass_min_kg ||
                            d.motor_strength_max > d.motor_strength_min;
    EXPECT_TRUE(suite.init.joint_noise_rad > 0.0 || suite.init.base_xy_noise_m > 0.0 || randomised)
        << entry.path() << ": its straight-stairs and flat cells would be one trajectory per seed";
    ++suites;
  }
  EXPECT_GE(suites, 13);
}

// docs/suites.md's table of shipped suites cannot drift: every suite file has its row, "| `NAME.json` | N × L s |",
// with N its expansion's episode count and L its episode length.
TEST(SuiteTest, TheDocsListEveryShippedSuiteWithItsEpisodeCount) {
  namespace fs = std::filesystem;
  std::ifstream in(fs::path(LOCOBENCH_SOURCE_DIR) / "docs" / "suites.md");
  const std::string docs((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (const fs::directory_entry& entry : fs::directory_iterator(fs::path(LOCOBENCH_SOURCE_DIR) / "suites")) {
    if (entry.path().extension() != ".json") continue;
    const Suite suite = LoadSuite(entry.path().string());
    std::string count = std::to_string(ExpandSuite(suite).size());
    for (int at = static_cast<int>(count.size()) - 3; at > 0; at -= 3) count.insert(static_cast<size_t>(at), ",");
    const std::string row = "| `" + entry.path().filename().string() + "` | " + count + " × " +
                            FormatNumber(suite.episode_length_s) + " s |";
    EXPECT_NE(docs.find(row), std::string::npos) << "docs/suites.md lacks the row " << row;
  }
}

// The resolved suite in results.json has every section with its defaults filled in.
TEST(SuiteTest, TheResolvedSuiteHasEverySection) {
  const Suite suite = ParseSuite(SmallSuite(), "suite.json");
  EXPECT_EQ(suite.resolved["physics"]["decimation"], 4);
  EXPECT_EQ(suite.resolved["gait"]["frequency_hz"], 2.0);
  EXPECT_EQ(suite.resolved["randomisation"]["friction"], json({0.6, 1.0}));
  EXPECT_EQ(suite.resolved["randomisation"]["push"]["interval_s"], 1.0);
  EXPECT_EQ(suite.resolved["randomisation"]["motor_strength"], json({1.0, 1.0}));
  EXPECT_FALSE(ParseSuite(
                   [] {
                     json doc = SmallSuite();
                     doc.erase("randomisation");
                     return doc;
                   }(),
                   "suite.json")
                   .resolved["randomisation"]
                   .contains("push"));
}

}  // namespace
}  // namespace locobench::bench

namespace locobench::bench {
namespace {

json SweepSuite(const json& sweeps) {
  json doc = SmallSuite();
  doc["policies"] = {"builtin:trot"};
  doc["terrains"] = {{{"type", "stairs_straight"}, {"difficulties", {0.0, 0.5}}}};
  doc["sweeps"] = sweeps;
  return doc;
}

// A sweep adds one episode per value for every other combination, names the point in the id after the terrain, and
// keeps the episode seed along the sweep (common random numbers).
TEST(SuiteSweepTest, EachValueIsOneEpisodePerCombinationWithTheSameEpisodeSeed) {
  const Suite suite = ParseSuite(SweepSuite({{{"parameter", "friction"}, {"values", {0.2, 0.8}}},
                                             {{"parameter", "step_height_m"}, {"values", {0.05, 0.1, 0.15}}}}),
                                 "suite.json");
  const auto episodes = ExpandSuite(suite);
  ASSERT_EQ(episodes.size(), 1u * 1u * 2u * (2u + 3u) * 1u * 2u);
  EXPECT_EQ(episodes[0].id, "go1/builtin:trot/stairs_straight@0/friction=0.2/forward/seed3");
  EXPECT_EQ(episodes[4].id, "go1/builtin:trot/stairs_straight@0/step_height_m=0.05/forward/seed3");
  EXPECT_EQ(episodes[4].sweep, (reports::SweepPoint{"step_height_m", 0.05}));
  for (size_t i : {2u, 4u, 6u, 8u}) EXPECT_EQ(episodes[i].episode_seed, episodes[0].episode_seed) << i;
  EXPECT_NE(episodes[1].episode_seed, episodes[0].episode_seed);  // another seed

  // A terrain parameter replaces what the difficulty gives; an episode parameter leaves the terrain alone and so
  // shares its ground with the other points of its sweep.
  EXPECT_EQ(EpisodeTerrainSpec(suite, episodes[4]).params.at("step_height_m"), 0.05);
  EXPECT_TRUE(EpisodeTerrainSpec(suite, episodes[0]).params.empty());
  EXPECT_EQ(TerrainKeyOf(episodes[0]), TerrainKeyOf(episodes[2]));  // friction 0.2 and 0.8: one ground
  EXPECT_NE(TerrainKeyOf(episodes[4]), TerrainKeyOf(episodes[6]));  // risers 5 and 10 cm: two

  // Without sweeps ids and seeds are as before.
  EXPECT_EQ(ExpandSuite(ParseSuite(SmallSuite(), "suite.json"))[0].id, "go1/builtin:stand/flat@0/forward/seed3");
}

TEST(SuiteSweepTest, BadSweepsNameTheFieldAndTheRule) {
  EXPECT_EQ(SuiteError(SweepSuite({{{"parameter", "frictoin"}, {"values", {0.5}}}})),
            "suite.json: sweeps[0].parameter: 'frictoin' is not a parameter of terrains[0] (stairs_straight) and not "
            "an episode parameter (known: friction, added_mass_kg, motor_strength, push_velocity_mps, command_scale, "
            "landing_m, num_steps, start_m, step_height_m, tread_m)");
  EXPECT_EQ(SuiteError(SweepSuite({{{"parameter", "friction"}, {"values", {0.5, 0.5}}}})),
            "suite.json: sweeps[0].values[1]: repeats 0.5");
  EXPECT_EQ(SuiteError(SweepSuite({{{"parameter", "friction"}, {"values", json::array()}}})),
            "suite.json: sweeps[0].values: must hold 1 to 1000 numbers");
  EXPECT_EQ(SuiteError(SweepSuite({{{"parameter", "friction"}, {"values", {-0.5}}}})),
            "suite.json: sweeps[0].values[0]: must be in [0, 10], got -0.5");
  EXPECT_EQ(SuiteError(SweepSuite(
                {{{"parameter", "friction"}, {"values", {0.5}}}, {{"parameter", "friction"}, {"values", {1}}}})),
            "suite.json: sweeps[1].parameter: 'friction' is swept twice");
  EXPECT_EQ(SuiteError(SweepSuite({{{"parameter", "step_height_m"}, {"values", {-0.1}}}})),
            "suite.json: sweeps[0].values[0]: for terrains[0] (stairs_straight): params.step_height_m: must be in [0, "
            "10], got -0.1");
  EXPECT_EQ(SuiteError(SweepSuite({{{"parameter", "friction"}, {"values", {0.5}}, {"value", 1}}})),
            "suite.json: sweeps[0].value: unknown field (known: parameter, values)");

  json pushes = SweepSuite({{{"parameter", "push_velocity_mps"}, {"values", {0.5, 1.0}}}});
  pushes["randomisation"].erase("push");
  EXPECT_EQ(SuiteError(pushes),
            "suite.json: sweeps[0].parameter: push_velocity_mps needs pushes: set randomisation.push.interval_s");

  json flat = SweepSuite({{{"parameter", "step_height_m"}, {"values", {0.1}}}});
  flat["terrains"].push_back({{"type", "flat"}});
  EXPECT_NE(SuiteError(flat).find("sweeps[0].parameter: 'step_height_m' is not a parameter of terrains[1] (flat)"),
            std::string::npos)
      << SuiteError(flat);
}

// The fastest command_scale point sizes the tiles.
TEST(SuiteSweepTest, TilesFitTheLargestCommandScale) {
  json doc = SmallSuite();
  doc["episode_length_s"] = 10;  // 0.4 m/s for 10 s: 4 m, a 9 m wide tile (2 × (4 + 0.5))
  doc["sweeps"] = {{{"parameter", "command_scale"}, {"values", {0.5, 2.0}}}};  // twice as fast: 8 m, 17 m
  const Suite suite = ParseSuite(doc, "suite.json");
  EXPECT_EQ(suite.terrains[1].spec.length_m, 24.0);
  EXPECT_EQ(suite.terrains[1].spec.width_m, 17.0);
  EXPECT_EQ(CommandReach(suite).first, 8.0);
}

}  // namespace
}  // namespace locobench::bench
