// `locobench train CONFIG [--out DIR] [--resume] [--jobs N] [--quiet] [--iterations N]`: trains a policy with the
// paper's method (train/, docs/training.md) and writes its package to DIR/policy/. SIGINT or SIGTERM stop it after the
// current iteration with a checkpoint (exit 130); --resume continues from it.
#pragma once

#include <CLI/CLI.hpp>

namespace locobench::bench {

void AddTrainCommand(CLI::App& root);

}  // namespace locobench::bench
