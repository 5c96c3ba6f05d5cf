// A training run (docs/training.md): the phases of the config in order — DAgger from the teacher, the critic fitted to
// the distilled policy's returns, PPO — over environments stepped in parallel, with one JSON line per iteration, learning
// curves, checkpoints and the exported policy package.
//
// Output directory: train_log.jsonl, learning_curves.png, checkpoint.lbtrain, policy/ (the latest actor as a
// package), policy-distilled/ (the actor at the end of DAgger), config.json (the config as read).
//
// Determinism: every episode is drawn from (config seed, iteration, environment, episode index); the learner's
// generator and all weights are in the checkpoint; so a run's weights do not depend on --jobs, and a run resumed from
// a checkpoint continues as the uninterrupted run would, bit for bit.
#pragma once

#include <atomic>
#include <cstdint>
#include <string>

#include "robots/robot_model.h"
#include "train/training_config.h"

namespace locobench::train {

struct TrainerOptions {
  std::string out_dir;
  std::string data_root;  // the teacher's tuning files (policies/builtin/params)
  int jobs = 1;           // environment-stepping threads
  bool resume = false;    // continue from out_dir/checkpoint.lbtrain
  bool progress = true;   // a progress line per iteration on stderr
  // Set from a signal handler: the run writes a checkpoint after the current iteration and returns.
  const std::atomic<bool>* stop = nullptr;
  // Stop after this many iterations in this call (0: run to the end); tests interrupt runs with it.
  int max_iterations = 0;
  // The binary's version and commit (bench's VersionLine), recorded in the exported package's provenance.
  std::string build;
};

struct TrainerResult {
  std::int64_t iterations = 0;  // done in total (all calls)
  std::int64_t samples = 0;     // control steps learned from, in total
  double wall_time_s = 0.0;     // in total
  bool finished = false;        // every phase's iterations done
};

TrainerResult RunTraining(const TrainingConfig& config, const robots::RobotModel& robot, const TrainerOptions& options);

}  // namespace locobench::train
