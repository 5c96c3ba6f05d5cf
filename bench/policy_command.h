// `locobench policy inspect PATH [--robot ROBOT] [--json]`: a policy package's tensors, operators and specs, and its
// check against its robot (joint names exist, sizes agree). A failed check exits 2 like any bad input.
#pragma once

#include <CLI/CLI.hpp>

namespace locobench::bench {

void AddPolicyCommand(CLI::App& root);

}  // namespace locobench::bench
