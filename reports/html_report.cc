#include "reports/html_report.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <vector>

#include "reports/markdown_html.h"
#include "reports/replay_data.h"
#include "reports/replay_frames.h"
#include "reports/replay_geometry.h"
#include "reports/replay_viewer.h"
#include "reports/report_tables.h"
#include "reports/results_dir.h"
#include "reports/summary_md.h"
#include "reports/trace.h"

namespace locobench::reports {
namespace {

namespace fs = std::filesystem;

// A script to inline, or why it cannot be: "</script" or "<!--" inside it would end or confuse the element.
std::optional<std::string> ReadScript(const fs::path& path, std::string* why) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    *why = path.string() + " is missing (Debian package libjs-three; scripts/setup.sh installs it)";
    return std::nullopt;
  }
  std::ostringstream text;
  text << in.rdbuf();
  std::string script = text.str();
  std::string lower = script;
  for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (lower.find("</script") != std::string::npos || lower.find("<!--") != std::string::npos) {
    *why = path.string() + " cannot be inlined (it contains </script or <!--)";
    return std::nullopt;
  }
  return script;
}

std::string Image(const std::string& dir, const std::string& relative, const std::string& alt) {
  if (!fs::exists(fs::path(dir) / relative)) return "";
  return "<img class=\"plot\" loading=\"lazy\" src=\"" + HtmlEscape(relative) + "\" alt=\"" + HtmlEscape(alt) + "\">\n";
}

std::string ElementId(const EpisodeRow& row) { return "episode-" + SafeFileStem(row.id); }

// Terrains the traced episodes walked on, each once (every robot and policy of a terrain, difficulty and seed
// meets the same ground): by the grid's address, else by its contents.
class TerrainSet {
 public:
  int Add(std::shared_ptr<const HeightGrid> grid) {
    for (size_t i = 0; i < grids_.size(); ++i) {
      const HeightGrid& g = *grids_[i];
      if (grids_[i] == grid || (g.nx == grid->nx && g.ny == grid->ny && g.cell_m == grid->cell_m &&
                                g.origin_W == grid->origin_W && g.heights_m == grid->heights_m)) {
        return static_cast<int>(i);
      }
    }
    grids_.push_back(std::move(grid));
    return static_cast<int>(grids_.size() - 1);
  }
  nlohmann::json Json() const {
    nlohmann::json out = nlohmann::json::array();
    for (const auto& g : grids_) out.push_back(ReplayTerrainJson(*g));
    return out;
  }

 private:
  std::vector<std::shared_ptr<const HeightGrid>> grids_;
};

struct TracedEpisode {
  const EpisodeRow* row = nullptr;
  int replay = -1;   // index into the replay data's episodes; -1: none
  std::string note;  // why there is no replay
};

// The replay data of the traced episodes; fills each one's replay index or note, and notes for the whole page.
nlohmann::json BuildReplays(const std::string& dir, const ReplaySources& sources, double rate_hz,
                            std::vector<TracedEpisode>* traced, std::vector<std::string>* notes) {
  nlohmann::json data{{"robots", nlohmann::json::object()}, {"episodes", nlohmann::json::array()}};
  TerrainSet terrains;
  std::map<std::string, std::shared_ptr<const robots::RobotModel>> models;
  std::map<std::string, std::string> robot_errors;
  for (TracedEpisode& episode : *traced) {
    const EpisodeRow& row = *episode.row;
    try {
      if (!models.count(row.robot) && !robot_errors.count(row.robot)) {
        try {
          models[row.robot] = sources.robot(row.robot);
          if (!models[row.robot]) throw std::runtime_error("not loaded");
          const ReplayRobot robot = MakeReplayRobot(*models[row.robot]);
          for (const std::string& warning : robot.warnings) notes->push_back(row.robot + ": " + warning);
          data["robots"][row.robot] = ReplayRobotJson(robot);
        } catch (const std::exception& error) {
          robot_errors[row.robot] = error.what();
        }
      }
      if (robot_errors.count(row.robot))
        throw std::runtime_error("robot " + row.robot + ": " + robot_errors[row.robot]);
      const std::string path = (fs::path(dir) / row.trace).string();
      const ReplayFrames frames = MakeReplayFrames(*models[row.robot], ReadTraceCsv(path), path, rate_hz);
      if (frames.num_frames() == 0) throw std::runtime_error("the trace has no sample with a finite pose");
      std::shared_ptr<const HeightGrid> grid = sources.terrain ? sources.terrain(row) : nullptr;
      nlohmann::json terrain = nullptr;
      if (grid) terrain = terrains.Add(std::move(grid));
      episode.replay = static_cast<int>(data["episodes"].size());
      data["episodes"].push_back(
          {{"id", row.id}, {"robot", row.robot}, {"terrain", terrain}, {"frames", ReplayFramesJson(frames)}});
    } catch (const std::exception& error) {
      episode.note = error.what();
    }
  }
  data["terrains"] = terrains.Json();
  return data;
}

std::string MetricsTable(const EpisodeRow& row) {
  std::string html = "<table><thead><tr><th>metric</th><th class=\"num\">value</th></tr></thead><tbody>\n";
  for (const auto& [name, value] : row.metrics) {
    html += "<tr><td>" + HtmlEscape(name) + "</td><td class=\"num\">" +
            HtmlEscape(value.value ? FormatSignificant(*value.value) : "– (" + value.status + ")") + "</td></tr>\n";
  }
  return html + "</tbody></table>\n";
}

// Whether a row is a failure to show first: scored for success and not successful.
bool Failed(const EpisodeRow& row) {
  if (!IsScoredForSuccess(row.status)) return false;
  const auto it = row.metrics.find("success");
  return row.status != EpisodeStatus::kCompleted || it == row.metrics.end() || !it->second.value ||
         *it->second.value < 0.5;
}

// The replay the page opens on: the first fall (or divergence), else the first episode that completed without
// success, else the hardest success (highest difficulty, then sweep value), else the first.
int FirstReplay(const std::vector<TracedEpisode>& traced) {
  const TracedEpisode* best = nullptr;
  for (const bool fell : {true, false}) {
    for (const TracedEpisode& e : traced) {
      if (e.replay >= 0 && Failed(*e.row) && fell == (e.row->status != EpisodeStatus::kCompleted)) return e.replay;
    }
  }
  for (const TracedEpisode& e : traced) {
    if (e.replay < 0) continue;
    if (best == nullptr ||
        std::pair{e.row->difficulty, e.row->sweep.value} > std::pair{best->row->difficulty, best->row->sweep.value}) {
      best = &e;
    }
  }
  return best != nullptr ? best->replay : 0;
}

std::string Title(const EpisodeRow& row) {
  return row.robot + " / " + row.policy + " / " + row.terrain_type + " " + FormatSignificant(row.difficulty, 2) +
         " / " + row.command.name + " / seed " + std::to_string(row.seed);
}

}  // namespace

std::string HtmlReport(const Results& results, const std::string& dir, const ReplaySources& sources,
                       const HtmlReportOptions& options) {
  std::vector<TracedEpisode> traced;
  for (const EpisodeRow& row : results.episodes) {
    if (!row.trace.empty()) traced.push_back({&row, -1, ""});
  }
  std::vector<std::string> notes;
  std::string why_no_three;
  const std::optional<std::string> three = ReadScript(fs::path(options.three_js_dir) / "three.min.js", &why_no_three);
  std::string orbit_why;
  const std::optional<std::string> orbit =
      ReadScript(fs::path(options.three_js_dir) / "examples/js/controls/OrbitControls.js", &orbit_why);
  nlohmann::json replays;
  if (!three) {
    notes.push_back(why_no_three + ": no 3D replays");
  } else if (!sources.robot) {
    notes.push_back("no 3D replays: " + sources.unavailable);
  } else if (!traced.empty()) {
    replays = BuildReplays(dir, sources, options.replay_rate_hz, &traced, &notes);
  }
  const bool has_replays = replays.is_object() && !replays["episodes"].empty();
  if (has_replays && !orbit) notes.push_back("the camera cannot be turned: " + orbit_why);

  const std::string suite = results.context.suite.value("name", "");
  std::string html =
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>locobench: " + HtmlEscape(suite) +
      "</title>\n<link rel=\"icon\" href=\"data:,\">\n<style>" + kReportStyle + kReportTablesStyle +
      "</style>\n</head>\n<body data-compact-columns=\"" + std::to_string(kCompactColumns) +
      "\">\n<nav><a href=\"#summary\">summary</a><a href=\"#sweeps\">sweeps</a>"
      "<a href=\"#replay-section\">3D replay</a><a href=\"#episodes\">traced episodes</a></nav>\n";
  html += "<section id=\"summary\">\n" + MarkdownToHtml(SummaryMarkdown(results)) + "</section>\n";

  html += "<section id=\"sweeps\">\n<h2>Success against difficulty and swept parameters</h2>\n";
  std::string sweeps;
  for (const SuccessCurvePlot& plot : SuccessCurvePlots(results.aggregates)) {
    const std::string caption = plot.axis == "difficulty" ? plot.terrain_type : plot.terrain_type + ", " + plot.axis;
    sweeps += Image(dir, SuccessPlotRelativePath(plot.terrain_type, plot.axis), caption);
  }
  html += sweeps.empty() ? "<p>No terrain or parameter was swept over two or more values.</p>\n"
                         : "<div class=\"plots\">\n" + sweeps + "</div>\n";
  html += "</section>\n";

  html += "<section id=\"replay-section\">\n<h2>3D replay</h2>\n";
  if (has_replays) {
    const int first = FirstReplay(traced);
    html += "<div id=\"replay\" data-ready=\"0\" data-first=\"" + std::to_string(first) +
            "\">\n<div class=\"controls\"><select id=\"replay-episode\">";
    for (const TracedEpisode& e : traced) {
      if (e.replay >= 0) {
        html += "<option value=\"" + std::to_string(e.replay) + "\"" + (e.replay == first ? " selected" : "") + ">" +
                HtmlEscape(e.row->id + " (" + ShortOutcome(*e.row) + ")") + "</option>";
      }
    }
    html +=
        "</select><button id=\"replay-play\" type=\"button\">play</button>"
        "<input id=\"replay-time\" type=\"range\" min=\"0\" max=\"0\" step=\"1\" value=\"0\" "
        "aria-label=\"replay time\"><span id=\"replay-clock\"></span></div>\n"
        "<div id=\"replay-canvas\"></div>\n<p id=\"replay-status\" class=\"note\"></p>\n</div>\n"
        "<p>Drag to turn the camera, scroll to zoom; the camera follows the base.</p>\n";
  } else if (traced.empty()) {
    html += "<p>The suite traced no episode (its <code>traces</code> setting).</p>\n";
  }
  for (const std::string& note : notes) html += "<p class=\"note\">" + HtmlEscape(note) + "</p>\n";
  html += "</section>\n";

  html += "<section id=\"episodes\">\n<h2>Traced episodes</h2>\n";
  if (!traced.empty()) {
    html +=
        "<table class=\"episode-list\"><thead><tr><th>robot</th><th>policy</th><th>terrain</th>"
        "<th class=\"num\">difficulty</th><th>command</th><th class=\"num\">seed</th><th>outcome</th></tr></thead>"
        "<tbody>\n";
    for (const TracedEpisode& e : traced) {
      const EpisodeRow& row = *e.row;
      html += "<tr><td>" + HtmlEscape(row.robot) + "</td><td>" + HtmlEscape(row.policy) + "</td><td>" +
              HtmlEscape(row.terrain_type) + "</td><td class=\"num\">" + FormatSignificant(row.difficulty, 2) +
              "</td><td>" + HtmlEscape(row.command.name) + "</td><td class=\"num\">" + std::to_string(row.seed) +
              "</td><td><a href=\"#" + ElementId(row) + "\">" + HtmlEscape(Outcome(row)) + "</a></td></tr>\n";
    }
    html += "</tbody></table>\n";
  }
  for (const TracedEpisode& e : traced) {
    const EpisodeRow& row = *e.row;
    html += "<article class=\"episode\" id=\"" + ElementId(row) + "\">\n<h3>" + HtmlEscape(Title(row)) + "</h3>\n";
    html += "<p><code>" + HtmlEscape(row.id) + "</code>: " + HtmlEscape(Outcome(row)) + "; trace <a href=\"" +
            HtmlEscape(row.trace) + "\">" + HtmlEscape(row.trace) + "</a></p>\n";
    if (e.replay >= 0) {
      html += "<p><button type=\"button\" data-replay=\"" + std::to_string(e.replay) +
              "\">show in the 3D replay</button></p>\n";
    } else if (!e.note.empty()) {
      html += "<p class=\"note\">No 3D replay: " + HtmlEscape(e.note) + "</p>\n";
    }
    html += "<div class=\"plots\">\n" + Image(dir, VelocityPlotRelativePath(row.id), "velocity tracking") +
            Image(dir, FootPlotRelativePath(row.id), "foot heights") +
            Image(dir, TerrainPlotRelativePath(row.id), "terrain and path") + "</div>\n";
    html += MetricsTable(row) + "</article>\n";
  }
  html += "</section>\n";

  if (has_replays) {
    html += "<script type=\"application/json\" id=\"replay-data\">" + JsonForScriptElement(replays) + "</script>\n";
    html += "<script>" + *three + "</script>\n";
    if (orbit) html += "<script>" + *orbit + "</script>\n";
    html += std::string("<script>") + kReplayViewerScript + "</script>\n";
  }
  html += std::string("<script>") + kReportTablesScript + "</script>\n";
  return html + "</body>\n</html>\n";
}

}  // namespace locobench::reports
