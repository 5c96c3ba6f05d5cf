// report.html (docs/results.md): one page a person opens from disk (file://, no server, no network) with the
// summary's tables, the sweep curves, and per traced episode its trace plots and a 3D replay — the terrain and the
// robot's links, posed by forward kinematics from the trace, with a time slider and play/pause (three.js).
//
// Tables come from SummaryMarkdown, so the page and summary.md never disagree; the curves and trace plots are the
// PNGs the directory already holds (linked by relative path, not copied); three.js (Debian's libjs-three) and the
// replay data are inlined, because Chromium loads neither ES modules nor fetch() from file://.
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "reports/height_grid.h"
#include "reports/results_model.h"
#include "robots/robot_model.h"

namespace locobench::reports {

// What a replay needs beyond results.json and the traces, which reports/ cannot make itself (robot files and terrain
// generators are bench's to resolve: bench/replay_sources.h). Either function may throw; the page then says why that
// episode has no replay.
struct ReplaySources {
  // The model of a row's robot, by EpisodeRow::robot.
  std::function<std::shared_ptr<const robots::RobotModel>(const std::string& robot)> robot;
  // The ground a row's episode walked on; nullptr: the flat plane. Rows on one ground may share one grid.
  std::function<std::shared_ptr<const HeightGrid>(const EpisodeRow& row)> terrain;
  // Why there are no sources at all (shown on the page when robot is empty).
  std::string unavailable = "no robot or terrain source was given";
};

struct HtmlReportOptions {
  std::string three_js_dir = "/usr/share/javascript/three";  // libjs-three: three.min.js, examples/js/controls/
  double replay_rate_hz = 25.0;
};

// The page for the results of directory dir (traces are read from it, through ReadTraceCsv).
std::string HtmlReport(const Results& results, const std::string& dir, const ReplaySources& sources,
                       const HtmlReportOptions& options = {});

}  // namespace locobench::reports
