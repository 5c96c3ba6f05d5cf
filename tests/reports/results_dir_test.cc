#include "reports/results_dir.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "reports/plots.h"
#include "reports/results_json.h"
#include "reports/trace.h"
#include "sample_results.h"

namespace locobench::reports {
namespace {

// Readable, and one stem per id: ids that differ only in replaced characters (the issue's `fwd:0.5` and `fwd_0.5`
// commands once shared one trace) or beyond the cut keep their own files; the length is capped.
TEST(ResultsDir, SafeFileStemsAreReadableUniqueAndBounded) {
  // FNV-1a of the id (python3: h = 0xcbf29ce484222325; h = ((h ^ b) * 0x100000001b3) % 2**64 per byte), low 32 bits.
  EXPECT_EQ(SafeFileStem("go1/builtin:trot/stairs/0.50/seed3"), "go1_builtin_trot_stairs_0.50_seed3-5d64eabb");
  EXPECT_EQ(SafeFileStem("..").substr(0, 4), "_..-");
  EXPECT_EQ(SafeFileStem("").substr(0, 2), "_-");
  EXPECT_NE(SafeFileStem("go1/trot/flat@0/fwd:0.5/seed3"), SafeFileStem("go1/trot/flat@0/fwd_0.5/seed3"));
  const std::string long_a(300, 'a'), long_b = std::string(299, 'a') + "b";
  EXPECT_EQ(SafeFileStem(long_a).size(), kMaxReadableStem + 9);
  EXPECT_NE(SafeFileStem(long_a), SafeFileStem(long_b));
  EXPECT_EQ(TraceRelativePath("a/b"), "traces/" + SafeFileStem("a/b") + ".csv.gz");
  EXPECT_EQ(SuccessPlotRelativePath("rough slope"), "plots/success_" + SafeFileStem("rough slope") + ".png");
  EXPECT_EQ(SuccessPlotRelativePath("stairs", "friction"), "plots/success_" + SafeFileStem("stairs/friction") + ".png");
}

TEST(ResultsDir, RunnerCallsProduceEveryFile) {
  const std::string dir = testing::TestOutputDir("results_dir");
  Results results = testing::MakeSweepResults();
  results.aggregates.clear();  // WriteResultsDirectory recomputes them
  EpisodeRow& marked = results.episodes[0];
  marked.trace.clear();
  WriteEpisodeArtifacts(dir, testing::MakeWalkingRecord(0.02), &marked);
  EXPECT_EQ(marked.trace, TraceRelativePath(marked.id));
  WriteResultsDirectory(dir, &results);

  namespace fs = std::filesystem;
  for (const std::string& f : {std::string("results.json"), std::string("summary.md"), marked.trace,
                               VelocityPlotRelativePath(marked.id), FootPlotRelativePath(marked.id),
                               SuccessPlotRelativePath("stairs")}) {
    EXPECT_TRUE(fs::exists(dir + "/" + f)) << f;
  }
  EXPECT_FALSE(fs::exists(dir + "/" + TerrainPlotRelativePath(marked.id)));  // no grid given
  EXPECT_GT(InspectPng(dir + "/" + SuccessPlotRelativePath("stairs")).non_background_pixels, 10000);
  const Results back = ReadResultsJson(dir + "/results.json");
  EXPECT_EQ(back.aggregates.size(), 3u);
  EXPECT_EQ(back.episodes[0].trace, marked.trace);
}

// trace_rate_hz thins the trace file, not the plots; a plot left out of the set is not drawn: 10 s at 50 Hz kept at 10
// Hz is every 5th row, and the last row.
TEST(ResultsDir, TraceRateKeepsEveryKthRowAndTheLast) {
  const std::string dir = testing::TestOutputDir("trace_rate");
  const metrics::EpisodeRecord record = testing::MakeWalkingRecord(0.02, 10.0);
  ASSERT_DOUBLE_EQ(record.control_dt_s, 0.02);
  const Trace full = MakeTrace(record);
  EpisodeRow row;
  row.id = "a";
  EpisodeArtifactOptions options;
  options.trace_rate_hz = 10.0;
  options.foot_plot = false;
  WriteEpisodeArtifacts(dir, record, &row, std::nullopt, options);
  const Trace thin = ReadTraceCsv(dir + "/" + row.trace);
  const size_t n = full.rows.size();
  ASSERT_EQ(thin.rows.size(), (n - 1) / 5 + 1 + ((n - 1) % 5 != 0 ? 1 : 0));
  EXPECT_EQ(static_cast<float>(thin.rows[1][0]), static_cast<float>(full.rows[5][0]));  // time_s
  EXPECT_EQ(static_cast<float>(thin.rows.back()[0]), static_cast<float>(full.rows.back()[0]));
  EXPECT_TRUE(std::filesystem::exists(dir + "/" + VelocityPlotRelativePath("a")));
  EXPECT_FALSE(std::filesystem::exists(dir + "/" + FootPlotRelativePath("a")));  // not asked for
}

}  // namespace
}  // namespace locobench::reports
