// `locobench report DIR` (redraw a results directory from its results.json) and `locobench compare A B`.
#pragma once

#include <CLI/CLI.hpp>

namespace locobench::bench {

void AddReportCommands(CLI::App& root);

}  // namespace locobench::bench
