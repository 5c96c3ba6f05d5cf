#include "bench/run_command.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <thread>

#include "bench/command.h"
#include "bench/gain_check.h"
#include "bench/provenance.h"
#include "bench/results_directory.h"
#include "bench/runner.h"
#include "bench/shard.h"
#include "bench/suite.h"
#include "common/error.h"
#include "reports/summary_md.h"

namespace locobench::bench {
namespace {

// Seconds between progress lines when stderr is not a terminal.
constexpr double kProgressLineInterval_s = 30.0;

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

// What the run's last line reports.
struct RunFigures {
  std::string suite, label, shard, results_path;
  size_t episodes = 0, ran = 0;
  int jobs = 0;
  double wall_s = 0.0, simulated_s = 0.0;
};

// The final line (or, with --json, the object): statuses counted, speed, where the results are.
void PrintFinalLine(const reports::Results& results, const RunFigures& run, bool json_output) {
  std::map<std::string, int> statuses;
  for (const auto& row : results.episodes) ++statuses[std::string(reports::ToString(row.status))];
  if (json_output) {
    nlohmann::json summary = {{"suite", run.suite},
                              {"episodes", run.episodes},
                              {"statuses", statuses},
                              {"jobs", run.jobs},
                              {"ran", run.ran},
                              {"wall_s", run.wall_s},
                              {"episodes_per_min", run.ran / run.wall_s * 60.0},
                              {"real_time_factor", run.simulated_s / run.wall_s},
                              {"results", run.results_path}};
    if (!run.shard.empty()) summary["shard"] = run.shard;
    std::cout << summary.dump(2) << "\n";
    return;
  }
  std::string counts;
  for (const auto& [status, n] : statuses) counts += (counts.empty() ? "" : ", ") + std::to_string(n) + " " + status;
  std::printf("%s: %zu episodes (%s); ran %zu in %s, %.1f episodes/min, %.0fx real time; results in %s\n",
              run.label.c_str(), run.episodes, counts.c_str(), run.ran, FormatDuration(run.wall_s).c_str(),
              run.ran / run.wall_s * 60.0, run.simulated_s / run.wall_s, run.results_path.c_str());
}

}  // namespace

reports::Results RunSuite(const Suite& suite, const RunSettings& args) {
  const std::vector<EpisodeSpec> suite_episodes = ExpandSuite(suite);
  std::optional<reports::ShardInfo> shard;
  std::vector<EpisodeSpec> episodes;  // this run's: the whole suite, or one shard of it
  if (args.shard.empty()) {
    episodes = suite_episodes;
  } else {
    const ShardSelection selection = ParseShardSelection(args.shard, "--shard");
    shard = reports::ShardInfo{selection.index, selection.count, SuiteHash(suite), suite_episodes.size(), {}};
    const std::vector<int> shard_of = AssignShards(suite, suite_episodes, selection.count);
    for (size_t i = 0; i < suite_episodes.size(); ++i) {
      if (shard_of[i] != selection.index) continue;
      episodes.push_back(suite_episodes[i]);
      shard->positions.push_back(i);
    }
  }
  const std::string label = suite.name + (shard ? " shard " + args.shard : "");
  const int jobs = args.jobs > 0 ? args.jobs : std::max(1u, std::thread::hardware_concurrency());
  std::string out = args.out;
  if (out.empty()) {
    out = "results/" + suite.name;
    if (shard) out += "/shards/" + std::to_string(shard->index) + "-of-" + std::to_string(shard->count);
  }

  const SuiteResources resources = LoadSuiteResources(suite);
  for (const robots::RobotModel& robot : resources.robots) {
    CheckGainStability(robot, suite.world.dt_s, LargestMotorStrength(suite), args.strict, std::cerr);
  }
  for (size_t p = 0; p < suite.policies.size(); ++p) {
    for (size_t r = 0; r < suite.robots.size(); ++r) {
      if (!resources.policy_errors[p][r].empty()) {
        std::cerr << "warning: " << suite.policies[p].label << " on " << suite.robot_labels[r]
                  << ": its episodes will have status error: " << resources.policy_errors[p][r] << "\n";
      }
    }
  }
  for (const std::string& warning : resources.policy_warnings) std::cerr << "warning: " << warning << "\n";
  const nlohmann::json inputs = SuiteInputs(suite, resources);
  ResultsDirectory directory(out, suite, args.shard, args.resume, inputs);
  std::vector<EpisodeSpec> todo;
  for (const EpisodeSpec& spec : episodes) {
    if (!directory.journal_rows().count(spec.id)) todo.push_back(spec);
  }
  const bool live_progress = !args.quiet && isatty(STDERR_FILENO);
  if (!args.quiet) {
    std::cerr << "locobench run " << label << ": " << episodes.size() << " episodes of " << suite.episode_length_s
              << " s on " << jobs << " worker(s) → " << out << "\n";
    if (todo.size() < episodes.size()) {
      std::cerr << "  resuming: " << episodes.size() - todo.size() << " episodes are in the journal, " << todo.size()
                << " to run\n";
    }
  }
  const auto start = std::chrono::steady_clock::now();
  auto elapsed_s = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };

  RunOptions options;
  options.jobs = jobs;
  double last_line_s = 0.0;
  std::atomic<long> simulated_us{0};  // episodes that fall end early: the real-time factor counts what ran
  options.on_record = [&](const EpisodeSpec& spec, reports::EpisodeRow* row, const metrics::EpisodeRecord& record,
                          const terrains::Heightfield* terrain) {
    directory.WriteEpisodeFiles(spec, row, record, terrain);
    if (args.on_record) args.on_record(spec, record, terrain);
    simulated_us += std::lround(static_cast<double>(record.samples.size()) * record.control_dt_s * 1e6);
  };
  options.on_episode = [&](const EpisodeSpec&, const reports::EpisodeRow& row, size_t done, size_t total) {
    directory.AppendToJournal(row);
    if (row.status == reports::EpisodeStatus::kError && !args.quiet) {
      std::cerr << (live_progress ? "\r\033[K" : "") << "error: " << row.id << ": " << row.message << "\n";
    }
    if (args.quiet) return;
    const double t = elapsed_s();
    const double eta = (total - done) * t / done;
    if (live_progress) {
      std::fprintf(stderr, "\r\033[K  %zu/%zu episodes  %.1f/min  elapsed %s  ETA %s", done, total, done / t * 60.0,
                   FormatDuration(t).c_str(), FormatDuration(eta).c_str());
      std::fflush(stderr);
      return;
    }
    // Off a terminal (a log file, CI, Slurm): a plain line now and then, never carriage returns.
    if (t - last_line_s < kProgressLineInterval_s && done < total) return;
    last_line_s = t;
    std::fprintf(stderr, "  %zu/%zu episodes (%.0f %%), %.1f/min, elapsed %s, ETA %s\n", done, total,
                 100.0 * done / total, done / t * 60.0, FormatDuration(t).c_str(), FormatDuration(eta).c_str());
    std::fflush(stderr);
  };
  const std::vector<reports::EpisodeRow> ran = RunEpisodes(suite, resources, todo, options);
  const double wall_s = elapsed_s();
  const double simulated_s = static_cast<double>(simulated_us) * 1e-6;
  if (live_progress) std::fprintf(stderr, "\r\033[K");

  // Rows in suite order: from this run, or from the journal.
  std::map<std::string, reports::EpisodeRow> by_id = directory.journal_rows();
  for (const auto& row : ran) by_id[row.id] = row;
  std::vector<reports::EpisodeRow> rows;
  for (const EpisodeSpec& spec : episodes) rows.push_back(by_id.at(spec.id));
  reports::Context context = MakeContext(suite, jobs);
  context.inputs = inputs;
  context.shard = shard;
  const reports::Results results = directory.Finish(std::move(rows), std::move(context));
  if (const std::string warning = reports::IdenticalSeedsWarning(results.aggregates); !warning.empty()) {
    std::cerr << "warning: " << warning << "\n";
  }

  PrintFinalLine(results,
                 {suite.name, label, args.shard, (std::filesystem::path(out) / "results.json").string(),
                  episodes.size(), todo.size(), jobs, wall_s, simulated_s},
                 args.json_output);
  return results;
}

namespace {

struct RunArgs {
  std::string suite;
  RunSettings settings;
};

void RunSuiteCommand(const RunArgs& args) {
  const reports::Results results = RunSuite(LoadSuite(ResolveSuiteArgument(args.suite)), args.settings);
  const auto errors = std::count_if(results.episodes.begin(), results.episodes.end(), [](const reports::EpisodeRow& r) {
    return r.status == reports::EpisodeStatus::kError;
  });
  if (errors > 0) {
    std::cerr << "error: " << errors << " of " << results.episodes.size()
              << " episodes ended in error (harness failures, listed in results.json); exit " << kExitEpisodeErrors
              << "\n";
    throw CLI::RuntimeError(kExitEpisodeErrors);
  }
}

}  // namespace

void AddRunCommand(CLI::App& root) {
  auto args = std::make_shared<RunArgs>();
  CLI::App* run = root.add_subcommand("run", "run every episode of a suite and write a results directory");
  run->add_option("SUITE", args->suite,
                  "suite file, or the name of a shipped suite (smoke → suites/smoke.json; format in docs/suites.md)")
      ->required();
  run->add_option("--out", args->settings.out, "results directory (default: results/SUITE_NAME)")
      ->check(NonEmptyPath());
  run->add_option("--jobs,-j", args->settings.jobs, "worker threads (default: all cores); results do not depend on it")
      ->check(WorkerCount());
  run->add_flag("--quiet,-q", args->settings.quiet, "print only the final line");
  run->add_flag("--strict", args->settings.strict,
                "refuse (exit 2) a robot whose PD gains are over the stability limit");
  run->add_flag("--resume", args->settings.resume,
                "keep the episodes already in DIR/journal.jsonl (from a run that stopped) and run only the rest");
  run->add_option("--shard", args->settings.shard,
                  "run only shard I of N (I/N, 1 <= I <= N): a fixed split of the suite's episodes that keeps a "
                  "terrain's episodes together; `locobench merge` joins the shards (default --out: "
                  "results/SUITE_NAME/shards/I-of-N)");
  run->add_flag("--json", args->settings.json_output, "print the final summary as JSON (results.json has everything)");
  run->callback([args] { RunSuiteCommand(*args); });
}

}  // namespace locobench::bench
