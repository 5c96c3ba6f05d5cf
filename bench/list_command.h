// `locobench list robots|policies|suites|terrains [--json]`: what this build finds under its data root, one line each
// (docs/commands.md): a robot's mass, degrees of freedom and feet; a policy's kind, robot and the gait it was trained
// with; a suite's episode count; a terrain type's summary. An entry that cannot be read is listed with why.
#pragma once

#include <CLI/CLI.hpp>

namespace locobench::bench {

void AddListCommand(CLI::App& root);

}  // namespace locobench::bench
