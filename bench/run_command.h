// `locobench run SUITE [--out DIR] [--jobs N] [--quiet]`.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <string>

#include "bench/suite.h"
#include "metrics/episode_record.h"
#include "reports/results_model.h"
#include "terrains/heightfield.h"

namespace locobench::bench {

// The exit code of a run that finished and wrote its results but has episodes with status error (a policy that
// cannot drive its robot, a policy that threw): distinct from 1 (a failed check), 2 (bad input), 3 (internal error).
inline constexpr int kExitEpisodeErrors = 4;

// How `run` (and `play`) run a suite.
struct RunSettings {
  std::string out;  // results directory; empty: results/SUITE_NAME (of a shard: …/shards/I-of-N)
  int jobs = 0;     // 0: all cores
  bool quiet = false;
  bool json_output = false;
  bool resume = false;
  bool strict = false;  // refuse robots whose PD gains are over the stability limit
  std::string shard;    // "I/N" or empty
  // Called with each episode's record (on the worker that ran it) after the results directory has its files.
  std::function<void(const EpisodeSpec&, const metrics::EpisodeRecord&, const terrains::Heightfield*)> on_record;
};

// Runs the suite's episodes (or one shard of them) into the results directory exactly as `locobench run` does, with
// its progress and final line, and returns the results it wrote. Episodes with status error are in them; the
// caller decides the exit code (kExitEpisodeErrors).
reports::Results RunSuite(const Suite& suite, const RunSettings& settings);

void AddRunCommand(CLI::App& root);

}  // namespace locobench::bench
