// `locobench report DIR`: redraw a results directory from its results.json.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

namespace locobench::bench {

void AddReportCommand(CLI::App& root);

// The results.json of a results directory, or `path` itself when it names a file; InputError when there is none.
std::string ResultsJsonPath(const std::string& path);

}  // namespace locobench::bench
