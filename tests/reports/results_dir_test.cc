#include "reports/results_dir.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "reports/plots.h"
#include "reports/results_json.h"
#include "sample_results.h"

namespace locobench::reports {
namespace {

TEST(ResultsDir, SafeFileStems) {
  EXPECT_EQ(SafeFileStem("go1/builtin:trot/stairs/0.50/seed3"), "go1_builtin_trot_stairs_0.50_seed3");
  EXPECT_EQ(SafeFileStem(".."), "_..");
  EXPECT_EQ(SafeFileStem(""), "_");
  EXPECT_EQ(TraceRelativePath("a/b"), "traces/a_b.csv");
  EXPECT_EQ(SuccessPlotRelativePath("rough slope"), "plots/success_rough_slope.png");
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

}  // namespace
}  // namespace locobench::reports
