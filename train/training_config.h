// A training run's configuration (train/configs/*.json, docs/training.md "Config"): the robot, the student's action
// interface, the environments (terrains, commands, randomisation), the teacher and each phase's schedule. Read like a
// suite: unknown keys and bad values are InputErrors "file: field: what is wrong".
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "episodes/episode_setup.h"
#include "terrains/terrain_registry.h"
#include "train/command_curriculum.h"
#include "train/command_sampler.h"
#include "train/distillation.h"
#include "train/ppo.h"
#include "train/reward.h"
#include "train/terrain_curriculum.h"

namespace locobench::train {

struct WeightedTerrain {
  terrains::TerrainSpec terrain;
  double weight = 1.0;  // relative probability that an episode runs on it
};

// The student's action interface: q_target = q_default + action_scale · a under PD (kp, kd) at the physics rate.
struct StudentConfig {
  double action_scale = 0.25;  // legged_gym's
  double kp = 20.0, kd = 0.5;  // the paper's gains (Section III-A)
  double initial_std = 0.3;    // σ of the action noise PPO starts from (rsl_rl's init_noise_std is 1.0: for a
                               // policy that already walks that would undo the warm start)
  // A policy package (a directory, as a suite names it) whose actor a fresh run starts from instead of torch's
  // initialisation: e.g. a distilled policy to fine-tune with PPO. Its interface must be this config's student's.
  std::string initial_policy;
};

struct TeacherConfig {
  std::string policy = "builtin:trot";
  nlohmann::json params = nlohmann::json::object();  // merged into the robot's tuning (policies/builtin/params)
};

struct DaggerConfig {
  int iterations = 100;
  // The probability that an episode is driven by the student grows linearly from `student_probability_start` at
  // iteration 0 to `student_probability_end` at `ramp_iterations`, and stays there (below 1: the teacher keeps
  // driving a share of the episodes, which keeps its states in every iteration's data).
  double student_probability_start = 0.0;
  double student_probability_end = 1.0;
  int ramp_iterations = 50;
  // The label of a control step: the mean of the teacher's labels at each physics step of it (true), or its label at
  // the first one (false). The student holds one target for the whole control step; the mean is the constant target
  // closest in torque to the teacher's over that step.
  bool label_mean = true;
  // > 0: the student acts with, and the run exports, an exponential moving average of the actor's parameters,
  // ā ← d·ā + (1 − d)·θ after each update (0: the last update's parameters). Each update clones one iteration's
  // samples only, and a policy fitted to one iteration's states can fail on the next one's; the average changes
  // by 1 − d of an update.
  double average_decay = 0.0;
  RegressionConfig regression;
  double learning_rate = 1e-3;
};

struct CriticFitConfig {
  int iterations = 5;
  RegressionConfig regression;
  double learning_rate = 1e-3;
};

struct TrainingConfig {
  std::string name;         // the exported policy's name
  std::string robot;        // robots/<robot>/
  std::string description;
  std::uint64_t seed = 1;
  int environments = 16;
  // Control steps each environment runs per iteration; each iteration starts fresh episodes (so that a checkpoint
  // between iterations resumes exactly) and cuts the last one as a time-out. 0: one episode length.
  int steps_per_environment = 0;
  double episode_length_s = 20.0;
  double physics_dt_s = 0.005;
  double control_dt_s = 0.02;  // the student's (the paper's 50 Hz)
  std::vector<WeightedTerrain> terrains;
  // With a curriculum the terrains are its columns (weights: their shares of the environments) and the difficulty
  // is each environment's level's; without one every episode draws a terrain by weight.
  CurriculumConfig curriculum;
  CommandRanges commands;
  // The exported package's training gait (policy.json "training.gait") where the middle of commands' ranges is not
  // the one to run it on: fields of a suite's "gait" (e.g. the swing height validation chose).
  nlohmann::json package_gait = nlohmann::json::object();
  CommandCurriculumConfig command_curriculum;  // widens commands.vx_mps during the run
  episodes::InitialRandomisation initial;
  episodes::Randomisation randomisation;
  StudentConfig student;
  TeacherConfig teacher;
  DaggerConfig dagger;
  CriticFitConfig critic_fit;
  PpoConfig ppo;
  int ppo_iterations = 0;  // PPO fine-tuning after the warm start (issue 13)
  double ppo_learning_rate = 1e-3;  // PPO's first learning rate; the KL rule adapts it
  RewardWeights reward;
  int checkpoint_interval = 10;  // iterations between checkpoints (and on SIGINT/SIGTERM, and at the end)
  nlohmann::json source;         // the file as read (exported into the policy's provenance)

  int decimation() const;             // physics steps per student control step
  int control_steps_per_episode() const;
  int rollout_steps() const { return steps_per_environment > 0 ? steps_per_environment : control_steps_per_episode(); }
};

TrainingConfig ParseTrainingConfig(const nlohmann::json& doc, const std::string& file);
TrainingConfig LoadTrainingConfig(const std::string& path);

}  // namespace locobench::train
