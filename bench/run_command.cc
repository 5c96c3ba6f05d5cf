#include "bench/run_command.h"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <thread>

#include "bench/results_directory.h"
#include "bench/runner.h"
#include "bench/suite.h"
#include "common/error.h"

namespace locobench::bench {
namespace {

struct RunArgs {
  std::string suite;
  std::string out;
  int jobs = 0;
  bool quiet = false;
  bool json_output = false;
};

std::string FormatDuration(double seconds) {
  const int s = static_cast<int>(seconds + 0.5);
  char text[32];
  if (s >= 3600) {
    std::snprintf(text, sizeof text, "%dh%02dm", s / 3600, (s / 60) % 60);
  } else {
    std::snprintf(text, sizeof text, "%dm%02ds", s / 60, s % 60);
  }
  return text;
}

void RunSuiteCommand(const RunArgs& args) {
  const Suite suite = LoadSuite(args.suite);
  const std::vector<EpisodeSpec> episodes = ExpandSuite(suite);
  const int jobs = args.jobs > 0 ? args.jobs : std::max(1u, std::thread::hardware_concurrency());
  const std::string out = args.out.empty() ? "results/" + suite.name : args.out;

  const SuiteResources resources = LoadSuiteResources(suite);
  for (size_t p = 0; p < suite.policies.size(); ++p) {
    for (size_t r = 0; r < suite.robots.size(); ++r) {
      if (!resources.policy_errors[p][r].empty()) {
        std::cerr << "warning: " << suite.policies[p].name << " on " << suite.robots[r]
                  << ": its episodes will have status error: " << resources.policy_errors[p][r] << "\n";
      }
    }
  }
  const bool live_progress = !args.quiet && isatty(STDERR_FILENO);
  if (!args.quiet) {
    std::cerr << "locobench run " << suite.name << ": " << episodes.size() << " episodes of "
              << suite.episode_length_s << " s on " << jobs << " worker(s) → " << out << "\n";
  }
  const auto start = std::chrono::steady_clock::now();
  auto elapsed_s = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };

  RunOptions options;
  options.jobs = jobs;
  options.on_episode = [&](const reports::EpisodeRow& row, size_t done, size_t total) {
    if (row.status == reports::EpisodeStatus::kError) {
      if (!args.quiet) std::cerr << (live_progress ? "\r\033[K" : "") << "error: " << row.id << ": " << row.message << "\n";
    }
    if (!live_progress) return;
    const double t = elapsed_s();
    const double per_min = done / t * 60.0;
    const double eta = (total - done) * t / done;
    std::fprintf(stderr, "\r\033[K  %zu/%zu episodes  %.1f/min  elapsed %s  ETA %s", done, total, per_min,
                 FormatDuration(t).c_str(), FormatDuration(eta).c_str());
    std::fflush(stderr);
  };
  RunOutput run = RunEpisodes(suite, resources, episodes, options);
  const double wall_s = elapsed_s();
  if (live_progress) std::fprintf(stderr, "\r\033[K");

  const reports::Results results = WriteResultsDirectory(suite, std::move(run), MakeContext(suite, jobs), out);
  std::map<std::string, int> statuses;
  for (const auto& row : results.episodes) ++statuses[std::string(reports::ToString(row.status))];
  std::string counts;
  for (const auto& [status, n] : statuses) counts += (counts.empty() ? "" : ", ") + std::to_string(n) + " " + status;
  const double simulated_s = static_cast<double>(episodes.size()) * suite.episode_length_s;
  const std::string results_path = (std::filesystem::path(out) / "results.json").string();
  if (args.json_output) {
    const nlohmann::json summary = {{"suite", suite.name},         {"episodes", episodes.size()},
                                    {"statuses", statuses},        {"jobs", jobs},
                                    {"wall_s", wall_s},            {"episodes_per_min", episodes.size() / wall_s * 60.0},
                                    {"real_time_factor", simulated_s / wall_s}, {"results", results_path}};
    std::cout << summary.dump(2) << "\n";
  } else {
    std::printf("%s: %zu episodes (%s) in %s, %.1f episodes/min, %.0fx real time; results in %s\n",
                suite.name.c_str(), episodes.size(), counts.c_str(), FormatDuration(wall_s).c_str(),
                episodes.size() / wall_s * 60.0, simulated_s / wall_s, results_path.c_str());
  }
}

}  // namespace

void AddRunCommand(CLI::App& root) {
  auto args = std::make_shared<RunArgs>();
  CLI::App* run = root.add_subcommand("run", "run every episode of a suite and write a results directory");
  run->add_option("SUITE", args->suite, "suite file (suites/*.json; format in docs/suites.md)")
      ->required()
      ->check(CLI::ExistingFile);
  run->add_option("--out", args->out, "results directory (default: results/SUITE_NAME)");
  run->add_option("--jobs,-j", args->jobs, "worker threads (default: all cores); results do not depend on it")
      ->check(CLI::NonNegativeNumber);
  run->add_flag("--quiet,-q", args->quiet, "print only the final line");
  run->add_flag("--json", args->json_output, "print the final summary as JSON (results.json has everything)");
  run->callback([args] { RunSuiteCommand(*args); });
}

}  // namespace locobench::bench
