#include "reports/plots.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>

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
  ExpectDrawn(dir + "/velocity_tracking.png", 1100, 36 + 30 + 3 * 290);  // title, legend row, panels
}

TEST(Plots, FootHeightsWithTerrainProfile) {
  const std::string dir = testing::TestOutputDir("plots_feet");
  const Trace trace = MakeTrace(testing::MakeWalkingRecord(0.08));
  PlotFootHeights(trace, "go1 / builtin:trot / stairs (0.08 m risers) / seed 1", dir + "/foot_heights.png");
  // Four rows of a whole-episode panel (840 px) and a window (560 px), under the title and the legend row.
  ExpectDrawn(dir + "/foot_heights.png", 1400, 36 + 30 + 4 * 250);
}

// Pixels of one BGR colour in a rectangle of a PNG.
long CountColor(const std::string& png, const cv::Rect& area, const cv::Vec3b& bgr) {
  const cv::Mat img = cv::imread(png, cv::IMREAD_COLOR);
  long n = 0;
  for (int r = area.y; r < area.y + area.height; ++r) {
    for (int c = area.x; c < area.x + area.width; ++c) n += img.at<cv::Vec3b>(r, c) == bgr;
  }
  return n;
}

TEST(Plots, FootHeightsMarkTheFallAndKeepTheLegendOffTheData) {
  const std::string dir = testing::TestOutputDir("plots_feet_fall");
  const Trace trace = MakeTrace(testing::MakeWalkingRecord(0.08, 6.0));
  FootPlotOptions options;
  options.end_time_s = 4.0;
  options.end_label = "fell at 4.00 s: FL_thigh touched the ground";
  options.window_s = std::pair{3.0, 5.0};
  const std::string marked = dir + "/fall.png", plain = dir + "/plain.png";
  PlotFootHeights(trace, "fall", marked, options);
  options.end_time_s.reset();
  PlotFootHeights(trace, "no fall", plain, options);
  // The fall is a red line through every panel: in the whole-episode panels (at 4 s of 6 s) and in the windows.
  const cv::Vec3b red(0, 0, 200);
  const cv::Rect rows(0, 66, 1400, 1000);
  EXPECT_GT(CountColor(marked, rows, red), 8 * 150);
  EXPECT_EQ(CountColor(plain, rows, red), 0);
  // The legend is its own row above the panels (the sole's blue sample line is there), not a box over the data.
  EXPECT_GT(CountColor(plain, cv::Rect(0, 36, 1400, 30), cv::Vec3b(178, 114, 0)), 0);
  // A window of no length is refused.
  options.window_s = std::pair{2.0, 2.0};
  EXPECT_THROW(PlotFootHeights(trace, "", dir + "/x.png", options), InputError);
}

TEST(Plots, TheDefaultFootWindowStartsBeforeTheFirstRiser) {
  // The walking record climbs 0.08 m risers: the first is under a foot at some time t1.
  const Trace trace = MakeTrace(testing::MakeWalkingRecord(0.08));
  const std::vector<double> t = trace.Column("time_s"), ground = trace.Column("FL_sole_ground_m");
  double first_riser = INFINITY;
  for (std::string foot : {"FL", "FR", "RL", "RR"}) {
    const std::vector<double> g = trace.Column(foot + "_sole_ground_m");
    for (size_t i = 0; i < g.size(); ++i) {
      if (std::abs(g[i] - g.front()) > 0.02) {
        first_riser = std::min(first_riser, t[i]);
        break;
      }
    }
  }
  ASSERT_TRUE(std::isfinite(first_riser));
  const auto [lo, hi] = DefaultFootPlotWindow(trace);
  EXPECT_NEAR(lo, std::max(t.front(), first_riser - 1.0), 1e-9);
  EXPECT_NEAR(hi - lo, 2.5, 1e-9);
  // Level ground: from the end of the 1 s settle window.
  const Trace flat = MakeTrace(testing::MakeWalkingRecord(0.0));
  const auto [flat_lo, flat_hi] = DefaultFootPlotWindow(flat);
  EXPECT_NEAR(flat_lo, flat.Column("time_s").front() + 1.0, 1e-9);
  EXPECT_NEAR(flat_hi - flat_lo, 2.5, 1e-9);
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
  ExpectDrawn(dir + "/success_vs_difficulty_stairs.png", 1000, 620 + 30);  // and a legend row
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
  // margin above, 50 px of tick labels and axis label below, and the legend row under the title.
  ExpectDrawn(dir + "/terrain_top_view.png", 1000, 68 + 30 + 529 + 50);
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
