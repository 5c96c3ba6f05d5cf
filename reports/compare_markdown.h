// The comparison as Markdown (the default output of `locobench compare`): the verdict and the failed checks first,
// then the two leaderboards side by side (A → B, each cell's change marked), the paired success table, the paired
// metric differences, the thresholds and what could not be paired.
// Numbers at 3 significant digits (summary_md.h's FormatSignificant).
#pragma once

#include <string>
#include <vector>

#include "reports/compare.h"
#include "reports/gate_rules.h"

namespace locobench::reports {

std::string ComparisonMarkdown(const Comparison& comparison, const std::vector<GateCheck>& checks,
                               bool allow_underpowered = false);

}  // namespace locobench::reports
