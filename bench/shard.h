// Splitting a suite's episodes into N shards (`locobench run SUITE --shard I/N`), each run as its own process or
// cluster task and put back together by `locobench merge`.
//
// The split is a pure function of the suite and N: every episode in exactly one shard, whatever machine computes it.
// Episodes that share a terrain (one terrain, difficulty and seed: every robot, policy and command on it) stay in one
// shard, so that a shard generates each terrain once, as an unsharded run does; a group is cut only when it alone
// would exceed a shard's share. Groups go to shards largest expected cost first, each to the least loaded shard
// (longest-processing-time list scheduling), so that no shard's expected cost exceeds another's by more than one
// group's.
#pragma once

#include <string>
#include <vector>

#include "bench/suite.h"

namespace locobench::bench {

struct ShardSelection {
  int index = 1;  // I in 1..count
  int count = 1;  // N
};

// "I/N" with 1 ≤ I ≤ N. Throws InputError(field, ...) otherwise.
ShardSelection ParseShardSelection(const std::string& text, const std::string& field);

// What an episode is expected to cost, in simulated seconds weighted by its ground: a heightfield's contact queries
// make a physics step about 1.7 times a plane's or an exact stepped mesh's (docs/performance.md: Go1 41,700 vs
// 29,300 and Ask1 26,000 vs 12,400 physics steps/s on flat vs rough ground). Falls, which end episodes early, are not
// known in advance.
double ExpectedEpisodeCost(const Suite& suite, const EpisodeSpec& episode);

// The shard (1..count) of each episode of ExpandSuite(suite), in that order.
std::vector<int> AssignShards(const Suite& suite, const std::vector<EpisodeSpec>& episodes, int count);

// Identifies the resolved suite (16 hex digits, FNV-1a of its JSON text): shards with equal hashes ran the same
// episodes with the same settings.
std::string SuiteHash(const Suite& suite);

}  // namespace locobench::bench
