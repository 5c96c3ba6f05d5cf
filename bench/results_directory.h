// Writing a results directory (docs/results.md): results.json, summary.md, traces/*.csv and plots/*.png.
#pragma once

#include <string>

#include "bench/runner.h"
#include "bench/suite.h"
#include "reports/results_model.h"

namespace locobench::bench {

// results.json's context for a run of `suite` on this build and machine.
reports::Context MakeContext(const Suite& suite, int jobs);

// Writes the traces and plots of the kept episodes, then (reports/results_dir.h) the aggregates, thresholds, sweep
// plots, summary.md and results.json, each atomically. Returns the results as written.
reports::Results WriteResultsDirectory(const Suite& suite, RunOutput run, reports::Context context,
                                       const std::string& dir);

}  // namespace locobench::bench
