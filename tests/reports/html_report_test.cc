// report.html (reports/html_report.h): the summary's tables, the plots that exist, and the replay data of each traced
// episode — one robot and one terrain however many episodes share them — or a note saying why there is none.
#include "reports/html_report.h"

#include <gtest/gtest.h>

#include <fstream>

#include "reports/results_dir.h"
#include "robots/robot_loader.h"
#include "sample_results.h"

namespace locobench::reports {
namespace {

namespace fs = std::filesystem;

// The sweep results with traces written for the first two episodes (go1's joint names, so that they can be posed).
struct TracedResults {
  std::string dir;
  Results results;
  std::string three_dir;  // a stand-in three.js: the page's script is tested in Chromium (tests/browser/)
};

TracedResults MakeTracedResults(const std::string& name) {
  TracedResults t;
  t.dir = testing::TestOutputDir(name);
  t.results = testing::MakeSweepResults();
  const robots::RobotModel go1 = robots::LoadRobot("go1");
  metrics::EpisodeRecord record = testing::MakeWalkingRecord(0.05, 4.0);
  record.joint_names.clear();
  for (const robots::Joint& joint : go1.joints()) record.joint_names.push_back(joint.name);
  for (size_t i = 0; i < 2; ++i) WriteEpisodeArtifacts(t.dir, record, &t.results.episodes[i]);
  t.three_dir = testing::TestOutputDir(name + "-three");
  std::ofstream(fs::path(t.three_dir) / "three.min.js") << "var THREE = {REVISION: 'stand-in'};";
  return t;
}

ReplaySources Go1OnOneGrid(int* terrain_calls) {
  ReplaySources sources;
  auto go1 = std::make_shared<const robots::RobotModel>(robots::LoadRobot("go1"));
  sources.robot = [go1](const std::string& robot) {
    if (robot != "go1") throw std::runtime_error("no such robot");
    return go1;
  };
  sources.terrain = [terrain_calls](const EpisodeRow&) {  // a new grid each time, of the same ground
    ++*terrain_calls;
    auto grid = std::make_shared<HeightGrid>();
    grid->nx = grid->ny = 4;
    grid->heights_m.assign(16, 0.05);
    return std::shared_ptr<const HeightGrid>(grid);
  };
  return sources;
}

nlohmann::json ReplayData(const std::string& html) {
  const std::string open = "<script type=\"application/json\" id=\"replay-data\">";
  const size_t begin = html.find(open);
  if (begin == std::string::npos) return nullptr;
  const size_t end = html.find("</script>", begin);
  return nlohmann::json::parse(html.substr(begin + open.size(), end - begin - open.size()));
}

TEST(HtmlReportTest, TablesPlotsAndOneRobotAndTerrainForTwoReplays) {
  const TracedResults t = MakeTracedResults("html-report");
  int terrain_calls = 0;
  HtmlReportOptions options;
  options.three_js_dir = t.three_dir;
  const std::string html = HtmlReport(t.results, t.dir, Go1OnOneGrid(&terrain_calls), options);

  EXPECT_NE(html.find("<h2>Aggregates</h2>"), std::string::npos);  // summary.md's tables, as HTML
  // The leaderboard comes first: before the aggregates.
  EXPECT_LT(html.find("<h2>Leaderboard</h2>"), html.find("<h2>Aggregates</h2>"));
  EXPECT_NE(html.find("<h3>go1</h3>"), std::string::npos);
  EXPECT_NE(html.find("<td>go1</td><td>builtin:trot</td><td>stairs</td>"), std::string::npos);
  EXPECT_NE(html.find("<h2>Difficulty at which success falls through 50 %</h2>"), std::string::npos);
  // Trace plots that exist are shown; the terrain top view was not drawn (no grid given), so it is not linked.
  const std::string velocity = VelocityPlotRelativePath(t.results.episodes[0].id);
  EXPECT_NE(html.find("src=\"" + velocity + "\""), std::string::npos);
  EXPECT_EQ(html.find(TerrainPlotRelativePath(t.results.episodes[0].id)), std::string::npos);
  EXPECT_NE(html.find("var THREE = {REVISION: 'stand-in'};"), std::string::npos);  // inlined, not linked

  const nlohmann::json data = ReplayData(html);
  ASSERT_TRUE(data.is_object());
  ASSERT_EQ(data["episodes"].size(), 2u);
  EXPECT_EQ(data["robots"].size(), 1u);
  EXPECT_EQ(data["terrains"].size(), 1u);  // the same ground twice is written once
  EXPECT_EQ(terrain_calls, 2);
  for (const nlohmann::json& e : data["episodes"]) {
    EXPECT_EQ(e["terrain"], 0);
    EXPECT_EQ(e["robot"], "go1");
    EXPECT_EQ(e["frames"]["num_frames"], 100);  // 4 s of 50 Hz samples at 25 Hz
  }
  EXPECT_EQ(data["robots"]["go1"]["links"].size(), robots::LoadRobot("go1").links().size());
  EXPECT_NE(html.find("data-replay=\"1\""), std::string::npos);
}

// The replay opens on a failed episode if there is one, else on the hardest success; outcomes are words.
TEST(HtmlReportTest, TheReplayOpensOnAFailureAndOutcomesAreWords) {
  TracedResults t = MakeTracedResults("html-report-first");
  int calls = 0;
  HtmlReportOptions options;
  options.three_js_dir = t.three_dir;
  std::string html = HtmlReport(t.results, t.dir, Go1OnOneGrid(&calls), options);
  EXPECT_NE(html.find("data-first=\"0\""), std::string::npos);  // two successes on the same difficulty: the first
  EXPECT_NE(html.find("<option value=\"0\" selected>"), std::string::npos);
  EXPECT_NE(html.find("(completed, successful)</option>"), std::string::npos);

  t.results.episodes[1].metrics["success"] = metrics::MetricValue::Of(0.0);
  t.results.episodes[1].metrics["progress_ratio"] = metrics::MetricValue::Of(0.31);
  html = HtmlReport(t.results, t.dir, Go1OnOneGrid(&calls), options);
  EXPECT_NE(html.find("data-first=\"1\""), std::string::npos);
  EXPECT_NE(html.find("<option value=\"1\" selected>"), std::string::npos);
  EXPECT_NE(html.find("completed, not successful (progress 0.31)"), std::string::npos);
  EXPECT_NE(html.find("<table class=\"episode-list\">"), std::string::npos);
  EXPECT_NE(html.find("data-compact-columns=\"10\""), std::string::npos);

  // A fall comes before a completed episode without success.
  t.results.episodes[0].status = EpisodeStatus::kFell;
  html = HtmlReport(t.results, t.dir, Go1OnOneGrid(&calls), options);
  EXPECT_NE(html.find("data-first=\"0\""), std::string::npos);
  t.results.episodes[0].status = EpisodeStatus::kCompleted;

  // A harder success beats an easier one when nothing failed.
  t.results.episodes[1].metrics["success"] = metrics::MetricValue::Of(1.0);
  t.results.episodes[1].difficulty = 0.5;
  html = HtmlReport(t.results, t.dir, Go1OnOneGrid(&calls), options);
  EXPECT_NE(html.find("data-first=\"1\""), std::string::npos);
}

TEST(HtmlReportTest, MissingThreeJsOrSourcesOrRobotAreNotedOnThePage) {
  const TracedResults t = MakeTracedResults("html-report-notes");
  int calls = 0;
  HtmlReportOptions options;
  options.three_js_dir = t.three_dir + "/absent";
  std::string html = HtmlReport(t.results, t.dir, Go1OnOneGrid(&calls), options);
  EXPECT_TRUE(ReplayData(html).is_null());
  EXPECT_NE(html.find(t.three_dir + "/absent/three.min.js is missing (Debian package libjs-three"), std::string::npos);

  options.three_js_dir = t.three_dir;
  ReplaySources none;
  none.unavailable = "the suite cannot be read back";
  html = HtmlReport(t.results, t.dir, none, options);
  EXPECT_TRUE(ReplayData(html).is_null());
  EXPECT_NE(html.find("no 3D replays: the suite cannot be read back"), std::string::npos);

  Results other = t.results;
  other.episodes[0].robot = "go2";
  html = HtmlReport(other, t.dir, Go1OnOneGrid(&calls), options);
  EXPECT_EQ(ReplayData(html)["episodes"].size(), 1u);
  EXPECT_NE(html.find("No 3D replay: robot go2: no such robot"), std::string::npos);
}

TEST(HtmlReportTest, TheResultsDirectoryGetsItsReport) {
  const TracedResults t = MakeTracedResults("html-report-dir");
  Results results = t.results;
  WriteResultsDirectory(t.dir, &results);
  std::ifstream in(fs::path(t.dir) / "report.html");
  const std::string html((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_NE(html.find("src=\"" + SuccessPlotRelativePath("stairs") + "\""), std::string::npos);  // the sweep curve
  EXPECT_NE(html.find("no robot or terrain source was given"), std::string::npos);
}

}  // namespace
}  // namespace locobench::reports
