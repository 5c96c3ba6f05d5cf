// Joining the shards of one suite (`locobench run SUITE --shard I/N`, docs/scale-out.md) into one results directory,
// as if the suite had run unsharded: the episodes in the suite's order (the same rows, byte for byte), their traces and
// plots copied, and everything derived from the rows — aggregates, thresholds, summary.md, sweep plots — drawn by
// the same reports::WriteResultsDirectory that `locobench run` ends with.
//
// Shards mix only when they are of one suite (equal suite hash), one split (equal N) and one build (version, commit,
// build type, Bullet); each index comes once, and every index 1..N must be there. Anything else is refused as an
// InputError naming the shard directory and what is wrong.
#pragma once

#include <string>
#include <vector>

#include "reports/results_model.h"

namespace locobench::bench {

// Reads the shard directories (each with a results.json whose context.shard is set), checks them and writes the
// merged directory `out`. Returns the merged results.
reports::Results MergeShards(const std::vector<std::string>& shard_dirs, const std::string& out);

}  // namespace locobench::bench
