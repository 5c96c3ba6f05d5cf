#include "bench/report_command.h"

#include <filesystem>
#include <iostream>

#include "common/error.h"
#include "reports/compare.h"
#include "reports/results_dir.h"
#include "reports/results_json.h"

namespace locobench::bench {
namespace {

namespace fs = std::filesystem;

// A results directory or its results.json.
std::string ResultsJsonPath(const std::string& path) {
  const fs::path p(path);
  const fs::path file = fs::is_directory(p) ? p / "results.json" : p;
  if (!fs::exists(file)) throw InputError(file.string(), "", "no such results file");
  return file.string();
}

}  // namespace

void AddReportCommands(CLI::App& root) {
  auto dir = std::make_shared<std::string>();
  CLI::App* report = root.add_subcommand(
      "report", "recompute aggregates and thresholds of a results directory from its episodes and redraw summary.md "
                "and the sweep plots (after editing or merging episodes)");
  report->add_option("DIR", *dir, "results directory")->required();
  report->callback([dir] {
    const std::string path = ResultsJsonPath(*dir);
    reports::Results results = reports::ReadResultsJson(path);
    reports::WriteResultsDirectory(fs::path(path).parent_path().string(), &results);
    std::cout << "redrew " << fs::path(path).parent_path().string() << ": " << results.episodes.size()
              << " episodes, " << results.aggregates.size() << " aggregates\n";
  });

  struct CompareArgs {
    std::string a, b;
    std::vector<std::string> metrics;
  };
  auto args = std::make_shared<CompareArgs>();
  CLI::App* compare = root.add_subcommand(
      "compare", "compare two results (A = baseline, B = candidate): metric deltas per aggregate, as Markdown");
  compare->add_option("A", args->a, "baseline results directory or results.json")->required();
  compare->add_option("B", args->b, "candidate results directory or results.json")->required();
  compare->add_option("--metric", args->metrics, "metrics to compare (repeatable; default: the summary's)");
  compare->callback([args] {
    const reports::Results a = reports::ReadResultsJson(ResultsJsonPath(args->a));
    const reports::Results b = reports::ReadResultsJson(ResultsJsonPath(args->b));
    std::cout << reports::ComparisonMarkdown(reports::CompareResults(a, b, args->metrics));
  });
}

}  // namespace locobench::bench
