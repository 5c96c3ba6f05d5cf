#include "bench/play_command.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <mutex>
#include <optional>

#include "bench/command.h"
#include "bench/replay_sources.h"
#include "bench/run_command.h"
#include "bench/suite.h"
#include "common/error.h"
#include "common/output_file.h"
#include "reports/episode_video.h"
#include "reports/results_dir.h"
#include "reports/summary_md.h"
#include "robots/robot_loader.h"

namespace locobench::bench {
namespace {

using nlohmann::json;

// "a,b,,c" → {"a", "b", "", "c"}; "" → {""}.
std::vector<std::string> SplitAtCommas(const std::string& text) {
  std::vector<std::string> items;
  for (size_t start = 0;;) {
    const size_t end = text.find(',', start);
    items.push_back(text.substr(start, end == std::string::npos ? std::string::npos : end - start));
    if (end == std::string::npos) return items;
    start = end + 1;
  }
}

// "a=1,b=2" → {"a": 1, "b": 2}; every value a number.
json KeyValues(const std::string& text, const std::string& option) {
  json out = json::object();
  for (const std::string& item : SplitAtCommas(text)) {
    const size_t eq = item.find('=');
    if (eq == std::string::npos || eq == 0) throw InputError(option, "", "'" + item + "' is not key=value");
    const std::string value = item.substr(eq + 1);
    const double number = ParseWholeNumber(value);
    if (std::isnan(number)) throw InputError(option, item.substr(0, eq), "'" + value + "' is not a number");
    out[item.substr(0, eq)] = number;
  }
  return out;
}

std::vector<double> CommandValues(const std::string& text) {
  std::vector<double> out;
  for (const std::string& item : SplitAtCommas(text)) {
    out.push_back(ParseWholeNumber(item));
    if (std::isnan(out.back())) throw InputError("--command", "", "'" + item + "' is not a number (vx,vy,wz)");
  }
  if (out.size() != 3) throw InputError("--command", "", "give three numbers: vx,vy,wz (m/s, m/s, rad/s)");
  return out;
}

std::string MetricText(const reports::EpisodeRow& row, const std::string& name) {
  const auto it = row.metrics.find(name);
  if (it == row.metrics.end()) return "–";
  return it->second.value ? reports::FormatSignificant(*it->second.value) : "– (" + it->second.status + ")";
}

void Play(const PlayArgs& args) {
  // Errors name "play" as the file; paths in the arguments are relative to the working directory. No file was read,
  // so results.json's inputs have none for the suite (its document is in context.suite).
  Suite suite = ParseSuite(PlaySuite(args), "play");
  suite.file.clear();
  if (!args.video.empty()) {
    reports::CheckVideoPath(args.video);
    RefuseNonRegularTarget(args.video);
  }
  // The video's inputs are kept from the episode as it ran (the terrain is gone after it).
  std::optional<metrics::EpisodeRecord> record;
  std::optional<reports::HeightGrid> ground;
  std::mutex mutex;
  RunSettings settings;
  settings.out = args.out.empty() ? "results/play" : args.out;
  settings.jobs = 1;
  settings.quiet = true;
  if (!args.video.empty()) {
    settings.on_record = [&](const EpisodeSpec&, const metrics::EpisodeRecord& r, const terrains::Heightfield* t) {
      const std::lock_guard lock(mutex);
      record = r;
      if (t != nullptr) ground = ToHeightGrid(*t);
    };
  }
  const reports::Results results = RunSuite(suite, settings);
  const reports::EpisodeRow& row = results.episodes.at(0);
  const std::filesystem::path out(settings.out);
  std::printf("%s\n  outcome: %s\n", row.id.c_str(), reports::Outcome(row).c_str());
  for (const char* name : {"success", "progress_ratio", "lin_vel_error_mps", "yaw_rate_error_radps", "time_to_fall_s",
                           "foot_clearance_m", "cost_of_transport", "torque_saturation_ratio"}) {
    std::printf("  %-24s %s\n", name, MetricText(row, name).c_str());
  }
  std::printf("  report: %s\n", (out / "report.html").c_str());
  if (!row.trace.empty()) std::printf("  trace:  %s\n", (out / row.trace).c_str());
  if (!args.video.empty()) {
    if (!record) throw InputError(args.video, "", "the episode recorded nothing to draw");
    const robots::RobotModel robot = robots::LoadRobot(suite.robots.at(0));
    reports::WriteEpisodeVideo(*record, robot, ground, args.video);
    std::printf("  video:  %s\n", args.video.c_str());
  }
  if (row.status == reports::EpisodeStatus::kError) throw CLI::RuntimeError(kExitEpisodeErrors);
}

}  // namespace

json PlaySuite(const PlayArgs& args) {
  json terrain = json::object();
  const size_t colon = args.terrain.find(':');
  terrain["type"] = args.terrain.substr(0, colon);
  if (colon != std::string::npos) {
    json params = KeyValues(args.terrain.substr(colon + 1), "--terrain");
    // The tile's size is the entry's, not a parameter of the generator.
    for (const char* key : {"length_m", "width_m"}) {
      if (params.contains(key)) {
        terrain[key] = params[key];
        params.erase(key);
      }
    }
    if (!params.empty()) terrain["params"] = params;
  }
  terrain["difficulties"] = {args.difficulty};
  const std::vector<double> command = CommandValues(args.command);
  json doc = {{"schema_version", 1},
              {"name", "play"},
              {"robots", {args.robot}},
              {"policies", {args.policy}},
              {"terrains", {terrain}},
              {"commands",
               {{{"name", "play"}, {"vx_mps", command[0]}, {"vy_mps", command[1]}, {"yaw_rate_radps", command[2]}}}},
              {"seeds", {args.seed}},
              {"episode_length_s", args.seconds},
              {"traces", "all"}};
  if (!args.gait.empty()) doc["gait"] = KeyValues(args.gait, "--gait");
  return doc;
}

void AddPlayCommand(CLI::App& root) {
  auto args = std::make_shared<PlayArgs>();
  CLI::App* play = root.add_subcommand(
      "play", "run one episode from the command line: a summary, its report.html and plots, and a video on request");
  play->add_option("--robot", args->robot, "robot (a shipped name, or a robot.json / URDF path)")->required();
  play->add_option("--policy", args->policy, "policy (builtin:trot, a package name or path)")->required();
  play->add_option("--terrain", args->terrain,
                   "TYPE[:param=value,...], e.g. stairs_straight:step_height_m=0.12 (length_m and width_m set the "
                   "tile; default flat; types: locobench list terrains)");
  play->add_option("--difficulty", args->difficulty, "terrain difficulty in [0, 1] (default 0)")
      ->check(FiniteRange(0.0, 1.0));
  play->add_option("--command", args->command,
                   "vx,vy,wz: forward and lateral speed [m/s], yaw rate [rad/s] (default 0.5,0,0)");
  play->add_option("--seconds", args->seconds, "episode length [s] (default 10)")->check(FiniteRange(0.1, 3600.0));
  play->add_option("--seed", args->seed, "the episode's seed (default 0)")->check(SeedValue());
  play->add_option("--gait", args->gait,
                   "the suite gait's fields as key=value,..., e.g. frequency_hz=2.5,swing_height_m=0.1 "
                   "(docs/suites.md \"gait\")");
  play->add_option("--out", args->out, "results directory (default results/play)")->check(NonEmptyPath());
  play->add_option("--video", args->video, "also write a video of the episode (.mp4, .avi or .gif)")
      ->check(NonEmptyPath());
  play->callback([args] { Play(*args); });
}

}  // namespace locobench::bench
