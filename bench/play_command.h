// `locobench play`: one episode from the command line, through the same suite machinery as `run` (a one-cell suite
// built from the arguments), with a one-screen summary, the episode's report.html and plots, and optionally a video.
#pragma once

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <string>

namespace locobench::bench {

struct PlayArgs {
  std::string robot, policy;
  std::string terrain = "flat";  // TYPE[:param=value,...]
  double difficulty = 0.0;
  std::string command = "0.5,0,0";  // vx,vy,wz [m/s, m/s, rad/s]
  double seconds = 10.0;
  std::uint64_t seed = 0;
  std::string gait;  // key=value,... of the suite's gait section
  std::string out;   // default results/play
  std::string video;
};

// The one-episode suite document `play` runs (docs/commands.md "play"): the same cell in a suite file gives the same
// episode, bit for bit. Throws InputError naming the option for a malformed --terrain, --command or --gait.
nlohmann::json PlaySuite(const PlayArgs& args);

void AddPlayCommand(CLI::App& root);

}  // namespace locobench::bench
