#include "reports/plots.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "common/error.h"
#include "sample_results.h"

namespace locobench::reports {
namespace {

// A drawn figure: the expected size, and a real amount of ink and colour (axes, text, lines), not a blank canvas.
void ExpectDrawn(const std::string& path, int width, int height) {
  ASSERT_TRUE(std::filesystem::exists(path)) << path;
  EXPECT_GT(std::filesystem::file_size(path), 10000u) << path;
  const PngInfo info = InspectPng(path);
  EXPECT_EQ(info.width, width);
  EXPECT_EQ(info.height, height);
  const long total = static_cast<long>(width) * height;
  EXPECT_GT(info.non_background_pixels, total / 50) << path;  // > 2 % ink
  EXPECT_LT(info.non_background_pixels, total) << path;       // not a filled rectangle
  EXPECT_GT(info.distinct_colors, 30) << path;                // anti-aliased, several colours
}

TEST(Plots, VelocityTrackingFromATrace) {
  const std::string dir = testing::TestOutputDir("plots");
  const Trace trace = MakeTrace(testing::MakeWalkingRecord());
  PlotVelocityTracking(trace, "go1 / builtin:trot / stairs 0.2 / seed 1", dir + "/velocity_tracking.png");
  ExpectDrawn(dir + "/velocity_tracking.png", 1100, 36 + 3 * 290);
}

TEST(Plots, FootHeightsWithTerrainProfile) {
  const std::string dir = testing::TestOutputDir("plots_feet");
  const Trace trace = MakeTrace(testing::MakeWalkingRecord(0.08));
  PlotFootHeights(trace, "go1 / builtin:trot / stairs (0.08 m risers) / seed 1", dir + "/foot_heights.png");
  ExpectDrawn(dir + "/foot_heights.png", 1240, 36 + 2 * 330);
}

TEST(Plots, SuccessVsDifficultyWithIntervals) {
  const std::string dir = testing::TestOutputDir("plots_sweep");
  Results r = testing::MakeSweepResults();
  // A second policy so the figure has two curves and a legend with both.
  std::vector<EpisodeRow> more = r.episodes;
  for (size_t i = 0; i < more.size(); ++i) {
    more[i].policy = "go1_seed_ppo";
    more[i].id += "-ppo";
    more[i].metrics["success"] = metrics::MetricValue::Of(i % 3 == 2 ? 0.0 : 1.0);
  }
  r.episodes.insert(r.episodes.end(), more.begin(), more.end());
  FillAggregatesAndThresholds(&r);
  PlotSuccessVsDifficulty(r.aggregates, r.thresholds, "stairs", "", dir + "/success_vs_difficulty_stairs.png");
  ExpectDrawn(dir + "/success_vs_difficulty_stairs.png", 1000, 620);
  EXPECT_THROW(PlotSuccessVsDifficulty(r.aggregates, r.thresholds, "gaps", "", dir + "/none.png"), InputError);
}

TEST(Plots, TerrainTopViewWithBasePath) {
  const std::string dir = testing::TestOutputDir("plots_terrain");
  HeightGrid grid;
  grid.cell_m = 0.05;
  grid.nx = 120;  // 6 m × 4 m
  grid.ny = 80;
  grid.origin_W = Eigen::Vector2d(-1.0, -2.0);
  for (int iy = 0; iy < grid.ny; ++iy) {
    for (int ix = 0; ix < grid.nx; ++ix) {
      const double x = grid.origin_W.x() + (ix + 0.5) * grid.cell_m;
      const double y = grid.origin_W.y() + (iy + 0.5) * grid.cell_m;
      grid.heights_m.push_back(testing::StairHeightM(x, 0.08) + 0.01 * std::sin(3 * y));
    }
  }
  const Trace trace = MakeTrace(testing::MakeWalkingRecord(0.08));
  PlotTerrainTopView(grid, trace, "stairs, difficulty 0.4, seed 1", dir + "/terrain_top_view.png");
  // Height from the grid's 3:2 aspect: the 6 m × 4 m grid drawn 794 px wide is 529 px tall; 68 px of title and
  // margin above, 50 px of tick labels and axis label below.
  ExpectDrawn(dir + "/terrain_top_view.png", 1000, 68 + 529 + 50);
  HeightGrid broken = grid;
  broken.heights_m.pop_back();
  EXPECT_THROW(PlotTerrainTopView(broken, trace, "", dir + "/x.png"), InputError);
}

TEST(Plots, MissingTraceColumnsAreInputErrors) {
  Trace t;
  t.columns = {"time_s"};
  t.rows = {{0.0}, {0.02}};
  try {
    PlotVelocityTracking(t, "", "/tmp/never.png");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "cmd_vx_mps");
  }
}

TEST(Plots, InspectPngRejectsNonImages) {
  EXPECT_THROW(InspectPng("/nonexistent.png"), InputError);
}

}  // namespace
}  // namespace locobench::reports
