// Writing a results directory (docs/results.md) while a suite runs, so that nothing is lost if the run stops:
//   journal.jsonl   one line per finished episode (its results.json row), appended and flushed as it finishes;
//   traces/, plots/ the marked episodes' trace CSV and plots, written as each finishes;
//   results.json, summary.md, sweep plots: at the end, from all the rows (reports/results_dir.h), atomically.
// `locobench run --resume` reads the journal and runs only the episodes it lacks.
#pragma once

#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "bench/directory_lock.h"
#include "bench/suite.h"
#include "metrics/episode_record.h"
#include "reports/results_model.h"
#include "terrains/heightfield.h"

namespace locobench::bench {

// The marker a results directory carries from its first run on (docs/results.md): `run` and `merge` replace the
// files of an earlier run only where it, or a run journal, is.
inline constexpr const char* kResultsMarker = ".locobench-results";

// Returns `dir` if a run may write its results there; else InputError naming it (the command exits 2), with nothing
// created or written:
//  - inside the project's tree (DataRoot()) but under results*/, build*/ or out/ (what .gitignore leaves out): a run
//    never writes among the sources;
//  - a directory that holds results.json, summary.md, report.html, plots/ or traces/ but neither the marker nor a
//    journal.jsonl: those files are someone else's, and a run would replace or delete them.
const std::string& CheckResultsDirectory(const std::string& dir);
// Writes the marker into `dir` (after CheckResultsDirectory, under the directory's lock).
void MarkResultsDirectory(const std::string& dir);

// results.json's context for a run of `suite` on this build and machine.
reports::Context MakeContext(const Suite& suite, int jobs);

class ResultsDirectory {
 public:
  // Creates and locks dir (DirectoryLock: a second run into it is refused). shard: "I/N" for a shard of the suite,
  // else empty. inputs: the run's input files with their digests (provenance.h SuiteInputs), recorded in the
  // journal's header with the resolved suite. resume: keep the journal of an earlier run of the same suite, shard and
  // inputs (its rows are returned by journal_rows()); a journal of anything else is refused, naming what differs.
  // Otherwise start a new journal and remove what an earlier run left (results.json, summary.md, report.html,
  // traces/*.csv.gz, plots/*.png), so that nothing of another suite or run survives beside it.
  ResultsDirectory(std::string dir, const Suite& suite, const std::string& shard, bool resume,
                   const nlohmann::json& inputs = nlohmann::json::object());

  // Rows of the journal that belong to this suite's episodes, by id (the last line per id wins; a torn last line,
  // from a run that was killed while writing, is skipped).
  const std::map<std::string, reports::EpisodeRow>& journal_rows() const { return journal_rows_; }

  // After one episode: its trace and plots when the suite marks it (setting row->trace). Safe to call from several
  // threads at once (each episode writes its own files).
  // `terrain`: the ground it walked on (nullptr: the flat plane), drawn under its path.
  void WriteEpisodeFiles(const EpisodeSpec& spec, reports::EpisodeRow* row, const metrics::EpisodeRecord& record,
                         const terrains::Heightfield* terrain) const;
  // Then its journal line (one caller at a time).
  void AppendToJournal(const reports::EpisodeRow& row);

  // Aggregates, thresholds, sweep plots, summary.md and results.json from the rows (in ExpandSuite order).
  reports::Results Finish(std::vector<reports::EpisodeRow> rows, reports::Context context);

  const std::string& dir() const { return dir_; }

 private:
  DirectoryLock lock_;
  std::string dir_;
  const Suite& suite_;
  std::map<std::string, reports::EpisodeRow> journal_rows_;
  std::ofstream journal_;
};

}  // namespace locobench::bench
