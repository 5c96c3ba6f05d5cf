// `locobench compare A B` / `locobench compare DIR --policy P --policy Q`: the paired comparison of two results or
// two policies and the regression gate on it (docs/compare.md). Exit 0: every check passed; 1: a regression (a
// failed check); 2: bad input (an unreadable file, an unknown metric or rule, nothing to pair).
#pragma once

#include <CLI/CLI.hpp>

namespace locobench::bench {

void AddCompareCommand(CLI::App& root);

}  // namespace locobench::bench
