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
  // Called after each episode that ran, from its worker, concurrently with other workers: for the episode's own
  // files (trace, plots), which may set row->trace.
  std::function<void(const EpisodeSpec& spec, reports::EpisodeRow* row, const metrics::EpisodeRecord& record)>
      on_record;
  // Called after each finished episode, serialised (one at a time): for progress and the journal.
  std::function<void(const EpisodeSpec& spec, const reports::EpisodeRow& row, size_t done, size_t total)> on_episode;
};

// What a run needs loaded once and shared read-only by every worker.
struct SuiteResources {
  std::vector<robots::RobotModel> robots;     // per suite robot
  // [policy][robot]: empty, or why that policy cannot drive that robot (its episodes get status "error").
  std::vector<std::vector<std::string>> policy_errors;
};

// Loads the suite's robots (InputError on a bad robot: nothing runs) and checks each policy against each robot.
SuiteResources LoadSuiteResources(const Suite& suite);

// Runs the given episodes (a subset of ExpandSuite(suite), e.g. those a journal lacks); rows in the given order.
std::vector<reports::EpisodeRow> RunEpisodes(const Suite& suite, const SuiteResources& resources, const std::vector<EpisodeSpec>& episodes,
                      const RunOptions& options);

// The terrain an episode walks on: the same for every robot and policy of a (terrain, difficulty, seed), so that
// comparisons are paired. nullptr for flat ground given as type "flat" with no parameters.
std::unique_ptr<terrains::Heightfield> MakeEpisodeTerrain(const Suite& suite, const EpisodeSpec& spec);

}  // namespace locobench::bench
