#include "bench/merge_command.h"

#include <filesystem>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>

#include "bench/command.h"
#include "bench/directory_lock.h"
#include "bench/merge.h"
#include "bench/results_directory.h"

namespace locobench::bench {

void AddMergeCommand(CLI::App& root) {
  struct MergeArgs {
    std::vector<std::string> shards;
    std::string out;
    bool json_output = false;
  };
  auto args = std::make_shared<MergeArgs>();
  CLI::App* merge =
      root.add_subcommand("merge",
                          "join the shards of one suite (locobench run --shard I/N) into one results directory, as an "
                          "unsharded run would have written it");
  merge->add_option("DIR", args->shards, "shard results directories (every shard 1..N of one suite and build)")
      ->required();
  merge->add_option("--out", args->out, "merged results directory")->required()->check(NonEmptyPath());
  merge->add_flag("--json", args->json_output, "print the summary as JSON");
  merge->callback([args] {
    const DirectoryLock lock(CheckResultsDirectory(args->out));  // one writer: not beside a run or another merge
    MarkResultsDirectory(args->out);
    const reports::Results merged = MergeShards(args->shards, args->out);
    std::map<std::string, int> statuses;
    for (const auto& row : merged.episodes) ++statuses[std::string(reports::ToString(row.status))];
    const std::string suite = merged.context.suite.value("name", "");
    const std::string results = (std::filesystem::path(args->out) / "results.json").string();
    if (args->json_output) {
      std::cout << nlohmann::json{{"suite", suite},
                                  {"shards", merged.context.merged_from.size()},
                                  {"episodes", merged.episodes.size()},
                                  {"statuses", statuses},
                                  {"results", results}}
                       .dump(2)
                << "\n";
    } else {
      std::cout << suite << ": merged " << merged.context.merged_from.size() << " shards, " << merged.episodes.size()
                << " episodes, " << merged.aggregates.size() << " aggregates; results in " << results << "\n";
    }
  });
}

}  // namespace locobench::bench
