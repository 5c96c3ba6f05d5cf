// locobench run end to end: determinism across worker counts and runs, failures kept per episode,
// and the results directory checked against the shipped schema.
#include "bench/runner.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

#include <unistd.h>

#include "../reports/json_schema_subset.h"
#include "bench/results_directory.h"
#include "bench/suite.h"
#include "common/error.h"
#include "policies/neural/onnx_writer.h"
#include "reports/results_dir.h"
#include "reports/results_json.h"
#include "small_suite.h"
#include "tests/temp_dir.h"

namespace locobench::bench {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using testing::SmallSuite;

fs::path TempDir(const std::string& name) {
  return locobench::testing::UniqueTempDir("runner-" + name);
}


std::string EpisodesJson(const std::vector<reports::EpisodeRow>& rows) {
  reports::Results results;
  results.episodes = rows;
  return json::parse(reports::ResultsToJsonString(results))["episodes"].dump();
}

TEST(RunnerTest, IdenticalEpisodesForOneAndTwoWorkersAndForASecondRun) {
  const Suite suite = ParseSuite(SmallSuite(), "suite.json");
  const SuiteResources resources = LoadSuiteResources(suite);
  const auto episodes = ExpandSuite(suite);
  RunOptions one;
  one.jobs = 1;
  RunOptions two;
  two.jobs = 2;
  const std::string a = EpisodesJson(RunEpisodes(suite, resources, episodes, one));
  const std::string b = EpisodesJson(RunEpisodes(suite, resources, episodes, two));
  const std::string c = EpisodesJson(RunEpisodes(suite, resources, episodes, two));
  EXPECT_EQ(a, b);
  EXPECT_EQ(b, c);
  EXPECT_NE(a.find("lin_vel_error_mps"), std::string::npos);
}

// A policy package whose network multiplies its input by NaN: every action it gives is NaN.
fs::path WriteNanPolicy(const fs::path& dir) {
  fs::create_directories(dir);
  policies::neural::OnnxGraphBuilder graph("nan_policy", 17);
  graph.AddInput("obs", {1, 12});
  graph.AddOutput("actions", {1, 12});
  const std::string w = graph.AddInitializer("w", {12, 12}, std::vector<float>(144, std::nanf("")));
  graph.AddNode("MatMul", "matmul", {"obs", w}, 1, {}, {"actions"});
  graph.Save((dir / "nan.onnx").string());
  json spec = {{"schema_version", 1},
               {"name", "nan-policy"},
               {"robot", "go1"},
               {"joints", {"FL_hip_joint", "FL_thigh_joint", "FL_calf_joint", "FR_hip_joint", "FR_thigh_joint",
                           "FR_calf_joint", "RL_hip_joint", "RL_thigh_joint", "RL_calf_joint", "RR_hip_joint",
                           "RR_thigh_joint", "RR_calf_joint"}},
               {"observation", {{{"term", "joint_positions"}}}},
               {"action", {{"offset", "default"}, {"scale", 0.25}, {"kp", 20.0}, {"kd", 0.5}}},
               {"control_dt_s", 0.02},
               {"model", {{"onnx", "nan.onnx"}, {"input", "obs"}, {"output", "actions"}}}};
  std::ofstream(dir / "policy.json") << spec.dump(2);
  return dir;
}

TEST(RunnerTest, APolicyThatOutputsNanDivergesWhileTheOthersComplete) {
  const fs::path dir = TempDir("nan");
  json doc = SmallSuite();
  doc["policies"] = {"builtin:stand", {{"path", WriteNanPolicy(dir / "nan-policy").string()}}};
  doc["terrains"] = {{{"type", "flat"}}};
  const Suite suite = ParseSuite(doc, (dir / "suite.json").string());
  const auto rows = RunEpisodes(suite, LoadSuiteResources(suite), ExpandSuite(suite), RunOptions{});
  ASSERT_EQ(rows.size(), 4u);
  for (const auto& row : rows) {
    if (row.policy == "builtin:stand") {
      EXPECT_EQ(row.status, reports::EpisodeStatus::kCompleted) << row.id << ": " << row.message;
    } else {
      EXPECT_EQ(row.status, reports::EpisodeStatus::kDiverged) << row.id << ": " << row.message;
      EXPECT_NE(row.message.find("not finite"), std::string::npos) << row.message;
    }
  }
}

// The run as `locobench run` does it: every episode recorded as it finishes, then the directory finished.
reports::Results RunIntoDirectory(const Suite& suite, const std::vector<EpisodeSpec>& episodes, const fs::path& dir,
                                  bool resume) {
  ResultsDirectory directory(dir.string(), suite, "", resume);
  std::vector<EpisodeSpec> todo;
  for (const auto& spec : episodes) {
    if (!directory.journal_rows().count(spec.id)) todo.push_back(spec);
  }
  RunOptions options;
  options.jobs = 2;
  options.on_record = [&](const EpisodeSpec& spec, reports::EpisodeRow* row, const metrics::EpisodeRecord& record,
                          const terrains::Heightfield* terrain) {
    directory.WriteEpisodeFiles(spec, row, record, terrain);
  };
  options.on_episode = [&](const EpisodeSpec&, const reports::EpisodeRow& row, size_t, size_t) {
    directory.AppendToJournal(row);
  };
  std::map<std::string, reports::EpisodeRow> by_id = directory.journal_rows();
  for (auto& row : RunEpisodes(suite, LoadSuiteResources(suite), todo, options)) by_id[row.id] = row;
  std::vector<reports::EpisodeRow> rows;
  for (const auto& spec : episodes) rows.push_back(by_id.at(spec.id));
  return directory.Finish(std::move(rows), MakeContext(suite, 2));
}

TEST(RunnerTest, ResultsDirectoryValidatesAgainstTheShippedSchema) {
  const fs::path dir = TempDir("results");
  const Suite suite = ParseSuite(SmallSuite(), "suite.json");
  RunIntoDirectory(suite, ExpandSuite(suite), dir, false);

  std::ifstream schema_file(std::string(LOCOBENCH_SOURCE_DIR) + "/docs/results-schema.json");
  reports::testing::SchemaSubsetValidator validator(json::parse(schema_file));
  std::ifstream results_file(dir / "results.json");
  const json results = json::parse(results_file);
  const auto errors = validator.Validate(results);
  EXPECT_TRUE(errors.empty()) << (errors.empty() ? "" : errors.front());
  EXPECT_EQ(results["episodes"].size(), 12u);
  EXPECT_FALSE(results["aggregates"].empty());
  EXPECT_TRUE(fs::exists(dir / "summary.md"));
  // First seed of each combination keeps a trace and its plots.
  EXPECT_TRUE(fs::exists(dir / reports::TraceRelativePath("go1/builtin:trot/flat@0/forward/seed3")));
  EXPECT_TRUE(fs::exists(dir / reports::VelocityPlotRelativePath("go1/builtin:trot/flat@0/forward/seed3")));
  EXPECT_TRUE(fs::exists(dir / reports::TerrainPlotRelativePath("go1/builtin:trot/random_uniform@0.5/forward/seed3")));
  EXPECT_TRUE(fs::exists(dir / reports::SuccessPlotRelativePath("random_uniform")));
  EXPECT_TRUE(fs::exists(dir / "traces" / "go1_builtin_trot_flat_0_forward_seed3-21405736.csv.gz"));  // readable
}

// A suite with sweeps: each point runs as its own episode with the parameter applied (the ground, the commands, the
// randomisation), results.json carries the points (and validates), and each sweep gets its curve and threshold.
TEST(RunnerTest, SweepPointsApplyTheirParameterAndGetTheirOwnCurves) {
  json doc = SmallSuite();
  doc["policies"] = {"builtin:trot"};
  doc["terrains"] = {{{"type", "stairs_straight"}}};
  doc["seeds"] = {3};
  doc["sweeps"] = {{{"parameter", "step_height_m"}, {"values", {0.02, 0.2}}},
                   {{"parameter", "command_scale"}, {"values", {0.5, 2.0}}},
                   {{"parameter", "friction"}, {"values", {0.3}}}};
  const Suite suite = ParseSuite(doc, "suite.json");
  const std::vector<EpisodeSpec> episodes = ExpandSuite(suite);
  ASSERT_EQ(episodes.size(), 5u);

  const SuiteResources resources = LoadSuiteResources(suite);
  const episodes::EpisodeSetup friction = MakeEpisodeSetup(suite, episodes[4], resources.robots[0], nullptr);
  EXPECT_EQ(friction.randomisation.friction_min, 0.3);
  EXPECT_EQ(friction.randomisation.friction_max, 0.3);
  EXPECT_EQ(friction.randomisation.push_max_velocity_mps, 0.3);  // the suite's, untouched
  const episodes::EpisodeSetup fast = MakeEpisodeSetup(suite, episodes[3], resources.robots[0], nullptr);
  EXPECT_DOUBLE_EQ(fast.commands.at(0).command.vx_mps, 0.8);
  EXPECT_EQ(fast.randomisation.friction_min, 0.6);  // the suite's range

  const fs::path dir = TempDir("sweeps");
  const reports::Results results = RunIntoDirectory(suite, episodes, dir, false);
  ASSERT_EQ(results.episodes.size(), 5u);
  const reports::EpisodeRow& high = results.episodes[1];
  EXPECT_EQ(high.id, "go1/builtin:trot/stairs_straight@0/step_height_m=0.2/forward/seed3");
  EXPECT_EQ(high.sweep, (reports::SweepPoint{"step_height_m", 0.2}));
  const auto riser = std::find_if(high.terrain_params.begin(), high.terrain_params.end(),
                                  [](const auto& p) { return p.first == "step_height_m"; });
  ASSERT_NE(riser, high.terrain_params.end());
  EXPECT_EQ(riser->second, 0.2);
  EXPECT_DOUBLE_EQ(results.episodes[3].command.segments.at(0).command.vx_mps, 0.8);  // recorded as run

  std::ifstream schema_file(std::string(LOCOBENCH_SOURCE_DIR) + "/docs/results-schema.json");
  reports::testing::SchemaSubsetValidator validator(json::parse(schema_file));
  std::ifstream results_file(dir / "results.json");
  const json written = json::parse(results_file);
  const auto errors = validator.Validate(written);
  EXPECT_TRUE(errors.empty()) << (errors.empty() ? "" : errors.front());
  EXPECT_EQ(written["episodes"][1]["sweep"], json({{"parameter", "step_height_m"}, {"value", 0.2}}));
  ASSERT_EQ(written["thresholds"].size(), 2u);  // one per sweep with two points; friction has one
  EXPECT_EQ(written["thresholds"][0]["axis"], "command_scale");
  EXPECT_EQ(written["thresholds"][1]["axis"], "step_height_m");
  EXPECT_TRUE(written["thresholds"][1].contains("value"));
  EXPECT_TRUE(fs::exists(dir / reports::SuccessPlotRelativePath("stairs_straight", "step_height_m")));
  EXPECT_TRUE(fs::exists(dir / reports::SuccessPlotRelativePath("stairs_straight", "command_scale")));
  EXPECT_FALSE(fs::exists(dir / reports::SuccessPlotRelativePath("stairs_straight", "friction")));  // one point
  EXPECT_FALSE(fs::exists(dir / reports::SuccessPlotRelativePath("stairs_straight")));              // one difficulty
}

// A run that stopped after some episodes (its journal holds them, the last line torn) resumes to the same episodes
// as an uninterrupted run.
// A policy entry's "gait" is laid over the suite's gait for that policy's episodes only (a policy trained to follow
// another swing height), and results.json's resolved suite records it whole.
TEST(RunnerTest, APolicysOwnGaitReplacesTheSuitesForItsEpisodesOnly) {
  json doc = SmallSuite();
  doc["policies"] = {"builtin:stand", {{"name", "builtin:trot"}, {"gait", {{"swing_height_m", 0.2}}}}};
  doc["terrains"] = {{{"type", "flat"}}};
  doc["seeds"] = {3};
  doc["gait"] = {{"frequency_hz", 2.5}, {"swing_height_m", 0.1}};
  const Suite suite = ParseSuite(doc, "suite.json");
  ASSERT_FALSE(suite.policies[0].gait.has_value());
  ASSERT_TRUE(suite.policies[1].gait.has_value());
  EXPECT_EQ(suite.resolved["policies"][1]["gait"]["swing_height_m"], 0.2);
  EXPECT_EQ(suite.resolved["policies"][1]["gait"]["frequency_hz"], 2.5);  // the suite's, under the entry's

  const std::vector<EpisodeSpec> episodes = ExpandSuite(suite);
  const SuiteResources resources = LoadSuiteResources(suite);
  int checked = 0;
  for (const EpisodeSpec& e : episodes) {
    const episodes::EpisodeSetup setup = MakeEpisodeSetup(suite, e, resources.robots[0], nullptr);
    EXPECT_DOUBLE_EQ(setup.gait.frequency_hz, 2.5) << e.id;
    EXPECT_DOUBLE_EQ(setup.gait.swing_height_m, e.policy == 1 ? 0.2 : 0.1) << e.id;
    ++checked;
  }
  EXPECT_EQ(checked, 2);

  doc["policies"][1]["gait"] = {{"swing_height_m", 2.0}};
  try {
    ParseSuite(doc, "suite.json");
    ADD_FAILURE() << "a swing height of 2 m was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("suite.json: policies[1].gait.swing_height_m:"), std::string::npos)
        << e.what();
  }
}

TEST(RunnerTest, ResumeFromAJournalGivesTheSameEpisodes) {
  const Suite suite = ParseSuite(SmallSuite(), "suite.json");
  const auto episodes = ExpandSuite(suite);
  const reports::Results full = RunIntoDirectory(suite, episodes, TempDir("full"), false);

  const fs::path dir = TempDir("resumed");
  const std::vector<EpisodeSpec> first_half(episodes.begin(), episodes.begin() + 5);
  RunIntoDirectory(suite, first_half, dir, false);
  std::ofstream(dir / "journal.jsonl", std::ios::app) << "{\"id\": \"go1/builtin:trot/fl";  // killed mid-write
  const reports::Results resumed = RunIntoDirectory(suite, episodes, dir, true);
  EXPECT_EQ(EpisodesJson(full.episodes), EpisodesJson(resumed.episodes));
  // The torn line was closed: a second resume finds every episode and runs none.
  ResultsDirectory again(dir.string(), suite, "", true);
  EXPECT_EQ(again.journal_rows().size(), episodes.size());
}

TEST(RunnerTest, ResumeRefusesTheJournalOfAnotherSuite) {
  const fs::path dir = TempDir("other_suite");
  const Suite suite = ParseSuite(SmallSuite(), "suite.json");
  { ResultsDirectory first(dir.string(), suite, "", false); }
  json edited = SmallSuite();
  edited["episode_length_s"] = 3;
  const Suite other = ParseSuite(edited, "suite.json");
  try {
    ResultsDirectory resumed(dir.string(), other, "", true);
    FAIL() << "resumed another suite's journal";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("journal_of.episode_length_s: was written by another suite"),
              std::string::npos)
        << error.what();
  }
}

// The journal's header carries every input's digest: after an input file changed (here: one robot file's digest),
// --resume is refused, naming the input, instead of mixing episodes of two models.
TEST(RunnerTest, ResumeRefusesChangedInputs) {
  const fs::path dir = TempDir("changed_inputs");
  const Suite suite = ParseSuite(SmallSuite(), "suite.json");
  json inputs = {{"robots", {{{"name", "go1"}, {"urdf_sha256", "aaaa"}}}}};
  { ResultsDirectory first(dir.string(), suite, "", false, inputs); }
  { ResultsDirectory same(dir.string(), suite, "", true, inputs); }
  inputs["robots"][0]["urdf_sha256"] = "bbbb";
  try {
    ResultsDirectory resumed(dir.string(), suite, "", true, inputs);
    FAIL() << "resumed a journal of other inputs";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("journal.jsonl: inputs.robots[0].urdf_sha256: an input file changed"),
              std::string::npos)
        << error.what();
  }
}

// One writer per directory: a second ResultsDirectory (another run) is refused with the holder's pid while the first
// holds it, and allowed once it is gone.
TEST(RunnerTest, ASecondRunIntoADirectoryInUseIsRefused) {
  const fs::path dir = TempDir("locked");
  const Suite suite = ParseSuite(SmallSuite(), "suite.json");
  {
    ResultsDirectory first(dir.string(), suite, "", false);
    try {
      ResultsDirectory second(dir.string(), suite, "", false);
      FAIL() << "two runs write one directory";
    } catch (const InputError& error) {
      EXPECT_NE(
          std::string(error.what()).find("is in use by another locobench run (pid " + std::to_string(::getpid()) + ")"),
          std::string::npos)
          << error.what();
    }
  }
  EXPECT_NO_THROW(ResultsDirectory(dir.string(), suite, "", false));
}

// A fresh run removes what an earlier run wrote (another suite's results.json would otherwise sit beside the new
// journal, and `report` redraw it), and leaves files it does not own.
TEST(RunnerTest, AFreshRunRemovesAnEarlierRunsFiles) {
  const fs::path dir = TempDir("fresh");
  fs::create_directories(dir / "traces");
  fs::create_directories(dir / "plots");
  for (const fs::path& file : {dir / "results.json", dir / "summary.md", dir / "report.html",
                               dir / "traces" / "old-1234abcd.csv.gz", dir / "plots" / "old-1234abcd_velocity.png",
                               dir / "notes.txt", dir / "plots" / "README", dir / "journal.jsonl"}) {
    std::ofstream(file) << "earlier run";
  }
  const Suite suite = ParseSuite(SmallSuite(), "suite.json");
  { ResultsDirectory fresh(dir.string(), suite, "", false); }
  EXPECT_TRUE(fs::exists(dir / kResultsMarker));
  for (const char* gone :
       {"results.json", "summary.md", "report.html", "traces/old-1234abcd.csv.gz", "plots/old-1234abcd_velocity.png"}) {
    EXPECT_FALSE(fs::exists(dir / gone)) << gone;
  }
  EXPECT_TRUE(fs::exists(dir / "notes.txt"));
  EXPECT_TRUE(fs::exists(dir / "plots" / "README"));
  EXPECT_TRUE(fs::exists(dir / "journal.jsonl"));
}

// Without the marker or a journal the files are someone else's: nothing is removed or replaced.
TEST(RunnerTest, ADirectoryThatIsNotAResultsDirectoryIsRefusedAndKeptWhole) {
  const fs::path dir = TempDir("foreign");
  fs::create_directories(dir / "plots");
  std::ofstream(dir / "results.json") << "mine";
  std::ofstream(dir / "plots" / "figure.png") << "mine";
  const Suite suite = ParseSuite(SmallSuite(), "suite.json");
  try {
    ResultsDirectory refused(dir.string(), suite, "", false);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("is not a locobench results directory"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(fs::exists(dir / "results.json"));
  EXPECT_TRUE(fs::exists(dir / "plots" / "figure.png"));
  EXPECT_FALSE(fs::exists(dir / "journal.jsonl"));
  EXPECT_FALSE(fs::exists(dir / kResultsMarker));
}

}  // namespace
}  // namespace locobench::bench
