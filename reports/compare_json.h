// The comparison as JSON (`locobench compare --json FILE|-`; every field in docs/compare.md): the verdict, the
// checks, the per-cell paired statistics, the thresholds and the unpaired episodes. Keys in a fixed order; missing or
// infinite numbers are null (an interval end beyond the tested difficulties is null with its side in the bounds).
#pragma once

#include <string>
#include <vector>

#include "reports/compare.h"
#include "reports/gate_rules.h"

namespace locobench::reports {

inline constexpr int kCompareSchemaVersion = 1;

std::string ComparisonToJsonString(const Comparison& comparison, const std::vector<GateRule>& rules,
                                   const std::vector<GateCheck>& checks, bool allow_underpowered = false);

}  // namespace locobench::reports
