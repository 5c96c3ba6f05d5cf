// Running a suite: every episode in its own World with its own generators, on N worker threads, into the rows of
// results.json. The episodes' results do not depend on N or on the order in which workers pick them up.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "bench/suite.h"
#include "metrics/episode_record.h"
#include "reports/results_model.h"
#include "robots/robot_model.h"

namespace locobench::bench {

struct RunOptions {
  int jobs = 1;
  // Called after each finished episode (from the worker that ran it, serialised), for progress and journals.
  std::function<void(const reports::EpisodeRow&, size_t done, size_t total)> on_episode;
};

// An episode whose record is kept for its trace and plots.
struct KeptEpisode {
  EpisodeSpec spec;
  metrics::EpisodeRecord record;
};

struct RunOutput {
  std::vector<reports::EpisodeRow> episodes;  // in ExpandSuite order
  std::vector<KeptEpisode> kept;              // the episodes the suite marks for traces, in ExpandSuite order
};

// What a run needs loaded once and shared read-only by every worker.
struct SuiteResources {
  std::vector<robots::RobotModel> robots;     // per suite robot
  // [policy][robot]: empty, or why that policy cannot drive that robot (its episodes get status "error").
  std::vector<std::vector<std::string>> policy_errors;
};

// Loads the suite's robots (InputError on a bad robot: nothing runs) and checks each policy against each robot.
SuiteResources LoadSuiteResources(const Suite& suite);

// Runs the given episodes (a subset of ExpandSuite(suite), e.g. those a journal lacks).
RunOutput RunEpisodes(const Suite& suite, const SuiteResources& resources, const std::vector<EpisodeSpec>& episodes,
                      const RunOptions& options);

// The terrain an episode walks on: the same for every robot and policy of a (terrain, difficulty, seed), so that
// comparisons are paired. nullptr for flat ground given as type "flat" with no parameters.
std::unique_ptr<terrains::Heightfield> MakeEpisodeTerrain(const Suite& suite, const EpisodeSpec& spec);

}  // namespace locobench::bench
