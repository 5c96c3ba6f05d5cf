#include "bench/report_command.h"

#include <filesystem>
#include <iostream>

#include "bench/directory_lock.h"
#include "bench/replay_sources.h"
#include "common/error.h"
#include "reports/results_dir.h"
#include "reports/results_json.h"

namespace locobench::bench {

namespace fs = std::filesystem;

std::string ResultsJsonPath(const std::string& path) {
  const fs::path p(path);
  const fs::path file = fs::is_directory(p) ? p / "results.json" : p;
  if (!fs::exists(file)) throw InputError(file.string(), "", "no such results file");
  return file.string();
}

void AddReportCommand(CLI::App& root) {
  auto dir = std::make_shared<std::string>();
  CLI::App* report = root.add_subcommand(
      "report", "recompute aggregates and thresholds of a results directory from its episodes and redraw summary.md "
                "and the sweep plots (after editing or merging episodes)");
  report->add_option("DIR", *dir, "results directory")->required();
  report->callback([dir] {
    const std::string path = ResultsJsonPath(*dir);
    reports::Results results = reports::ReadResultsJson(path);
    const std::string out = fs::path(path).parent_path().string();
    const DirectoryLock lock(out);  // not while a run writes it
    reports::WriteResultsDirectory(out, &results, SuiteReplaySources(results, out));
    std::cout << "redrew " << out << ": " << results.episodes.size() << " episodes, " << results.aggregates.size()
              << " aggregates\n";
  });
}

}  // namespace locobench::bench
