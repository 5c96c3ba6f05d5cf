// `locobench run SUITE [--out DIR] [--jobs N] [--quiet]`.
#pragma once

#include <CLI/CLI.hpp>

namespace locobench::bench {

void AddRunCommand(CLI::App& root);

}  // namespace locobench::bench
