// `locobench run SUITE [--out DIR] [--jobs N] [--quiet]`.
#pragma once

#include <CLI/CLI.hpp>

namespace locobench::bench {

// The exit code of a run that finished and wrote its results but has episodes with status error (a policy that
// cannot drive its robot, a policy that threw): distinct from 1 (a failed check), 2 (bad input), 3 (internal error).
inline constexpr int kExitEpisodeErrors = 4;

void AddRunCommand(CLI::App& root);

}  // namespace locobench::bench
