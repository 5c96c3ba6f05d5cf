#include "bench/merge.h"

#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>

#include "bench/build_info.h"
#include "bench/replay_sources.h"
#include "common/error.h"
#include "common/input_file.h"
#include "reports/results_dir.h"
#include "reports/results_json.h"

namespace locobench::bench {
namespace {

namespace fs = std::filesystem;

struct Shard {
  std::string dir;
  reports::Results results;
  const reports::ShardInfo& info() const { return *results.context.shard; }
};

// The episodes an unfinished run's journal has kept: its complete lines after the header (a torn last line runs
// again).
size_t JournalEpisodes(const fs::path& journal) {
  std::istringstream in(ReadInputFile(journal.string(), "the run journal"));
  std::string line;
  size_t episodes = 0;
  std::getline(in, line);
  while (std::getline(in, line)) episodes += !nlohmann::json::parse(line, nullptr, false).is_discarded();
  return episodes;
}

Shard ReadShard(const std::string& dir) {
  const fs::path results_path = fs::path(dir) / "results.json";
  if (!fs::exists(results_path)) {
    const fs::path journal = fs::path(dir) / "journal.jsonl";
    if (fs::exists(journal)) {
      throw InputError(dir, "",
                       "has no results.json: the shard has not finished (its journal holds " +
                           std::to_string(JournalEpisodes(journal)) +
                           " episodes); run it again with --resume to finish it");
    }
    throw InputError(dir, "", "has no results.json (not a results directory)");
  }
  Shard shard{dir, reports::ReadResultsJson(results_path.string())};
  const std::string file = results_path.string();
  if (!shard.results.context.shard) {
    throw InputError(file, "context.shard", "missing: not a shard (a run with --shard I/N)");
  }
  const reports::ShardInfo& info = shard.info();
  if (info.positions.size() != shard.results.episodes.size()) {
    throw InputError(file, "context.shard.positions",
                     "lists " + std::to_string(info.positions.size()) + " episodes, episodes has " +
                         std::to_string(shard.results.episodes.size()));
  }
  for (std::uint64_t position : info.positions) {
    if (position >= info.suite_episodes) {
      throw InputError(file, "context.shard.positions",
                       "position " + std::to_string(position) + " is beyond the suite's " +
                           std::to_string(info.suite_episodes) + " episodes");
    }
  }
  return shard;
}

// The fields that must agree between shards, with what they are called in an error.
void CheckSameRun(const Shard& first, const Shard& other) {
  const reports::Context& a = first.results.context;
  const reports::Context& b = other.results.context;
  const std::string file = (fs::path(other.dir) / "results.json").string();
  if (b.shard->suite_hash != a.shard->suite_hash || b.shard->suite_episodes != a.shard->suite_episodes) {
    throw InputError(file, "context.shard.suite_hash",
                     "is of another suite than " + first.dir + " (" + b.shard->suite_hash + " vs " +
                         a.shard->suite_hash +
                         "): shards of different suites (or of a suite edited between runs) "
                         "do not merge");
  }
  if (b.shard->count != a.shard->count) {
    throw InputError(file, "context.shard.count",
                     "is shard " + std::to_string(b.shard->index) + " of " + std::to_string(b.shard->count) + ", " +
                         first.dir + " is of " + std::to_string(a.shard->count) +
                         ": shards of different splits do not merge");
  }
  const std::pair<const char*, std::pair<std::string, std::string>> build[] = {
      {"locobench_version", {a.locobench_version, b.locobench_version}},
      {"git_commit", {a.git_commit, b.git_commit}},
      {"build_type", {a.build_type, b.build_type}},
      {"bullet_version", {a.bullet_version, b.bullet_version}}};
  for (const auto& [field, values] : build) {
    if (values.first != values.second) {
      throw InputError(file, std::string("context.") + field,
                       "'" + values.second + "' differs from " + first.dir + "'s '" + values.first +
                           "': shards of different builds do not merge");
    }
  }
  if (a.inputs != b.inputs) {
    throw InputError(
        file, "context.inputs",
        "differs from " + first.dir + "'s: the shards read different robot, policy, tuning or suite files");
  }
}

// The episode's files (trace CSV, its plots) from the shard into the merged directory.
void CopyEpisodeFiles(const Shard& shard, const reports::EpisodeRow& row, const fs::path& out) {
  if (row.trace.empty()) return;
  const fs::path trace = fs::path(shard.dir) / row.trace;
  if (!fs::exists(trace)) throw InputError(trace.string(), "", "missing (the trace of episode " + row.id + ")");
  for (const std::string& relative :
       {row.trace, reports::VelocityPlotRelativePath(row.id), reports::FootPlotRelativePath(row.id),
        reports::TerrainPlotRelativePath(row.id)}) {
    const fs::path from = fs::path(shard.dir) / relative;
    if (!fs::exists(from)) continue;  // the terrain plot exists only for episodes on a heightfield
    fs::create_directories((out / relative).parent_path());
    fs::copy_file(from, out / relative, fs::copy_options::overwrite_existing);
  }
}

}  // namespace

reports::Results MergeShards(const std::vector<std::string>& shard_dirs, const std::string& out) {
  if (shard_dirs.empty()) throw InputError("merge", "", "no shard directories given");
  std::map<int, Shard> by_index;
  for (const std::string& dir : shard_dirs) {
    Shard shard = ReadShard(dir);
    if (!by_index.empty()) CheckSameRun(by_index.begin()->second, shard);
    const int index = shard.info().index;
    if (const auto it = by_index.find(index); it != by_index.end()) {
      throw InputError(dir, "context.shard.index",
                       "overlaps " + it->second.dir + ": both are shard " + std::to_string(index) + " of " +
                           std::to_string(shard.info().count));
    }
    by_index.emplace(index, std::move(shard));
  }
  const reports::ShardInfo& first = by_index.begin()->second.info();
  std::string missing;
  for (int i = 1; i <= first.count; ++i) {
    if (!by_index.count(i)) missing += (missing.empty() ? "" : ", ") + std::to_string(i);
  }
  if (!missing.empty()) {
    size_t present = 0;
    for (const auto& [index, shard] : by_index) present += shard.results.episodes.size();
    throw InputError("merge", "",
                     "missing shard(s) " + missing + " of " + std::to_string(first.count) + ": " +
                         std::to_string(first.suite_episodes - present) + " of the suite's " +
                         std::to_string(first.suite_episodes) + " episodes are in none of the given directories");
  }

  // Every position of the suite exactly once.
  std::vector<const reports::EpisodeRow*> rows(first.suite_episodes, nullptr);
  std::vector<const Shard*> owner(first.suite_episodes, nullptr);
  for (const auto& [index, shard] : by_index) {
    for (size_t k = 0; k < shard.results.episodes.size(); ++k) {
      const std::uint64_t position = shard.info().positions[k];
      if (rows[position]) {
        throw InputError(shard.dir, "context.shard.positions",
                         "episode " + shard.results.episodes[k].id + " is also in " + owner[position]->dir);
      }
      rows[position] = &shard.results.episodes[k];
      owner[position] = &shard;
    }
  }
  size_t absent = 0;
  for (const auto* row : rows) absent += row == nullptr;
  if (absent > 0) {
    throw InputError(
        "merge", "",
        std::to_string(absent) + " of the suite's " + std::to_string(rows.size()) + " episodes are in no shard");
  }

  const fs::path out_dir(out);
  for (const auto& [index, shard] : by_index) {
    std::error_code ignored;
    if (fs::equivalent(shard.dir, out_dir, ignored)) {
      throw InputError("--out", "", out + " is shard " + std::to_string(index) + "'s own directory: merge elsewhere");
    }
  }
  fs::create_directories(out_dir);
  reports::Results merged;
  merged.context = by_index.begin()->second.results.context;
  merged.context.shard.reset();
  merged.context.created_utc = UtcNowIso8601();
  merged.context.jobs = 0;
  std::set<std::string> hosts;
  for (const auto& [index, shard] : by_index) {
    const reports::Context& c = shard.results.context;
    merged.context.merged_from.push_back({index, c.host, c.created_utc, c.jobs});
    merged.context.jobs += c.jobs;
    hosts.insert(c.host);
  }
  if (hosts.size() > 1) {
    merged.context.host.clear();
    for (const std::string& host : hosts) merged.context.host += (merged.context.host.empty() ? "" : ",") + host;
  }
  for (size_t position = 0; position < rows.size(); ++position) {
    CopyEpisodeFiles(*owner[position], *rows[position], out_dir);
    merged.episodes.push_back(*rows[position]);
  }
  reports::WriteResultsDirectory(out, &merged, SuiteReplaySources(merged, out));
  return merged;
}

}  // namespace locobench::bench
