#include "bench/results_directory.h"

#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <utility>

#include "bench/build_info.h"
#include "bench/command.h"
#include "bench/replay_sources.h"
#include "bench/runner.h"
#include "common/error.h"
#include "common/input_file.h"
#include "common/json_fields.h"
#include "common/output_file.h"
#include "reports/results_dir.h"
#include "reports/results_json.h"
#include "terrains/heightfield.h"

namespace locobench::bench {
namespace {

namespace fs = std::filesystem;

}  // namespace

const std::string& CheckResultsDirectory(const std::string& dir) {
  const fs::path resolved = ResolvedPath(dir), root = ResolvedPath(DataRoot());
  if (!resolved.empty() && IsInsideDirectory(resolved.string(), root.string())) {
    const fs::path relative = resolved.lexically_relative(root);
    const std::string top = relative.empty() || relative == "." ? "" : relative.begin()->string();
    if (!(top.rfind("results", 0) == 0 || top.rfind("build", 0) == 0 || top == "out")) {
      throw InputError(dir, "",
                       "is inside the project's tree " + root.string() +
                           ": results go outside it, or under its results/ (give another --out)");
    }
  }
  std::error_code ec;
  const bool ours = fs::exists(fs::path(dir) / kResultsMarker, ec) || fs::exists(fs::path(dir) / "journal.jsonl", ec);
  if (!ours) {
    for (const char* name : {"results.json", "summary.md", "report.html", "plots", "traces"}) {
      if (fs::exists(fs::path(dir) / name, ec)) {
        throw InputError(dir, "",
                         std::string("holds ") + name + " but is not a locobench results directory (no " +
                             kResultsMarker +
                             " or journal.jsonl): a run would replace what is there; give another --out");
      }
    }
  }
  return dir;
}

void MarkResultsDirectory(const std::string& dir) {
  WriteFileAtomically((fs::path(dir) / kResultsMarker).string(),
                      "a locobench results directory: `run` and `merge` replace the files of earlier runs here\n");
}

reports::Context MakeContext(const Suite& suite, int jobs) {
  reports::Context context;
  context.locobench_version = Version();
  context.git_commit = GitCommit();
  context.build_type = BuildType();
  context.bullet_version = BulletVersion();
  context.host = HostName();
  context.cpu = CpuDescription();
  context.created_utc = UtcNowIso8601();
  context.jobs = jobs;
  context.suite = suite.resolved;
  context.seeds = suite.seeds;
  return context;
}

namespace {

// The first place two journal headers differ ("inputs.robots[0].urdf_sha256"), or "" when equal.
std::string FirstDifference(const nlohmann::json& a, const nlohmann::json& b, const std::string& path) {
  if (a.type() != b.type()) return path;
  if (a.is_object()) {
    for (const auto& [key, value] : a.items()) {
      if (!b.contains(key)) return FieldPath(path, key);
      const std::string d = FirstDifference(value, b.at(key), FieldPath(path, key));
      if (!d.empty()) return d;
    }
    for (const auto& [key, value] : b.items()) {
      if (!a.contains(key)) return FieldPath(path, key);
    }
    return "";
  }
  if (a.is_array()) {
    for (size_t i = 0; i < std::min(a.size(), b.size()); ++i) {
      const std::string d = FirstDifference(a[i], b[i], IndexedPath(path, i));
      if (!d.empty()) return d;
    }
    return a.size() == b.size() ? "" : path;
  }
  return a == b ? "" : path;
}

// What a finished or failed earlier run wrote into the directory (docs/results.md), and nothing else.
void RemoveEarlierRunFiles(const fs::path& dir) {
  for (const char* name : {"results.json", "summary.md", "report.html"}) fs::remove(dir / name);
  for (const auto& [folder, extension] : {std::pair{"traces", ".gz"}, std::pair{"plots", ".png"}}) {
    if (!fs::is_directory(dir / folder)) continue;
    for (const fs::directory_entry& entry : fs::directory_iterator(dir / folder)) {
      if (entry.is_regular_file() && entry.path().extension() == extension) fs::remove(entry.path());
    }
  }
}

}  // namespace

ResultsDirectory::ResultsDirectory(std::string dir, const Suite& suite, const std::string& shard, bool resume,
                                   const nlohmann::json& inputs)
    : lock_(CheckResultsDirectory(dir)), dir_(std::move(dir)), suite_(suite) {
  MarkResultsDirectory(dir_);
  const fs::path journal_path = fs::path(dir_) / "journal.jsonl";
  // The first line names the suite (as resolved) the episodes belong to, the shard, and every input file with its
  // digest: a journal of another suite, shard or inputs, or of this suite edited since, is not resumed.
  nlohmann::json header_json{{"journal_of", suite.resolved}, {"inputs", inputs}};
  if (!shard.empty()) header_json["shard"] = shard;
  const std::string header = header_json.dump();
  bool ends_with_newline = true;
  RefuseNonRegularTarget(journal_path.string());
  if (resume && fs::exists(journal_path) && fs::file_size(journal_path) > 0) {
    std::set<std::string> ids;
    for (const EpisodeSpec& spec : ExpandSuite(suite)) ids.insert(spec.id);
    std::istringstream in(ReadInputFile(journal_path.string(), "the run journal"));
    std::string line;
    std::getline(in, line);
    if (line != header) {
      const nlohmann::json written = nlohmann::json::parse(line, nullptr, false);
      const std::string differs = written.is_discarded() ? "" : FirstDifference(header_json, written, "");
      const bool input_changed = differs.rfind("inputs", 0) == 0;
      throw InputError(journal_path.string(), differs.empty() ? "journal_of" : differs,
                       input_changed ? "an input file changed since the journal was written (its digest or path "
                                       "differs): run without --resume, or with another --out"
                                     : "was written by another suite or shard (or this one before an edit): run "
                                       "without --resume, or with another --out");
    }
    int line_number = 1;
    while (std::getline(in, line)) {
      ++line_number;
      try {
        reports::EpisodeRow row =
            reports::EpisodeFromJsonLine(line, journal_path.string() + ":" + std::to_string(line_number));
        if (ids.count(row.id)) journal_rows_[row.id] = std::move(row);
      } catch (const InputError&) {
        // A line cut short by a killed run: that episode runs again.
      }
    }
    in.clear();
    in.seekg(-1, std::ios::end);
    ends_with_newline = in.get() == '\n';
    journal_.open(journal_path, std::ios::app);
    if (!ends_with_newline) journal_ << '\n';  // close the torn line so the next row starts on its own
  } else {
    RemoveEarlierRunFiles(dir_);
    journal_.open(journal_path, std::ios::trunc);
    journal_ << header << '\n';
  }
  journal_.flush();
  if (!journal_) throw InputError(journal_path.string(), "", "cannot write the run journal");
}

void ResultsDirectory::WriteEpisodeFiles(const EpisodeSpec& spec, reports::EpisodeRow* row,
                                         const metrics::EpisodeRecord& record,
                                         const terrains::Heightfield* terrain) const {
  if (!spec.keep_trace) return;
  std::optional<reports::HeightGrid> grid;
  if (terrain) grid = ToHeightGrid(*terrain);
  reports::WriteEpisodeArtifacts(dir_, record, row, grid, suite_.artifacts);
}

void ResultsDirectory::AppendToJournal(const reports::EpisodeRow& row) {
  journal_ << reports::EpisodeToJsonLine(row) << '\n';
  journal_.flush();
  if (!journal_) throw InputError((fs::path(dir_) / "journal.jsonl").string(), "", "cannot write the run journal");
}

reports::Results ResultsDirectory::Finish(std::vector<reports::EpisodeRow> rows, reports::Context context) {
  reports::Results results;
  results.context = std::move(context);
  results.episodes = std::move(rows);
  reports::WriteResultsDirectory(dir_, &results, SuiteReplaySources(results, dir_));
  return results;
}

}  // namespace locobench::bench
