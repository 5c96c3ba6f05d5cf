// Learning cost of the trainer on the seed paper's networks (Table II; critic input 242), per training sample, so
// that batch sizes and epochs can be set against the simulation's cost (docs/training.md, "Update cost"):
//  - PpoUpdate/E/T/threads: one PPO update (5 epochs × 4 minibatches, rsl_rl's defaults) of a rollout of E
//    environments × T steps; items/s = rollout samples per second of update.
//  - PpoAct/E: the rollout's per-step inference (actor, Gaussian sample, critic) for E environments; items/s = samples.
// Nothing here asserts a time.
#include <benchmark/benchmark.h>

#include "train/actor_critic.h"
#include "train/ppo.h"
#include "train/rollout_buffer.h"

namespace {

using namespace locobench;
using namespace locobench::train;

// A rollout with fixed pseudo-random content: observations, rewards and a few dones.
RolloutBuffer FilledRollout(const ActorCritic& model, const Ppo& ppo, TrainingState* state, int envs, int steps) {
  RolloutBuffer buffer(envs, steps, model.actor_input_size(), model.critic_input_size(), model.action_size(),
                       model.velocity_size());
  Rng rng(7);
  auto fill = [&](Eigen::MatrixXf& m) {
    for (Eigen::Index i = 0; i < m.size(); ++i) m.data()[i] = static_cast<float>(rng.Uniform(-1.0, 1.0));
  };
  fill(buffer.actor_obs);
  fill(buffer.critic_obs);
  fill(buffer.true_velocity);
  for (int t = 0; t < steps; ++t) {
    ppo.Act(state, &buffer, t);
    Eigen::VectorXf rewards(envs), dones = Eigen::VectorXf::Zero(envs), time_outs = Eigen::VectorXf::Zero(envs);
    for (int e = 0; e < envs; ++e) rewards(e) = static_cast<float>(rng.Uniform(0.0, 0.02));
    if (t % 50 == 49) dones.setOnes();
    buffer.RecordStep(t, rewards, dones, time_outs, ppo.config().gamma);
  }
  return buffer;
}

void PpoUpdate(benchmark::State& bench) {
  const int envs = static_cast<int>(bench.range(0)), steps = static_cast<int>(bench.range(1));
  const ActorCritic model{ActorCriticConfig{}};
  PpoConfig config;
  config.num_threads = static_cast<int>(bench.range(2));
  const Ppo ppo(model, config);
  TrainingState state = MakeTrainingState(model, 1, 1e-3);
  const RolloutBuffer buffer = FilledRollout(model, ppo, &state, envs, steps);
  const Eigen::MatrixXf last = buffer.critic_obs.leftCols(envs);
  for (auto _ : bench) {
    TrainingState copy = state;
    benchmark::DoNotOptimize(ppo.Update(&copy, buffer, last));
  }
  bench.SetItemsProcessed(bench.iterations() * envs * steps);
}
BENCHMARK(PpoUpdate)
    ->ArgNames({"envs", "steps", "threads"})
    ->Args({24, 250, 1})
    ->Args({24, 250, 2})
    ->Args({48, 24, 1})
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

void PpoAct(benchmark::State& bench) {
  const int envs = static_cast<int>(bench.range(0));
  const ActorCritic model{ActorCriticConfig{}};
  const Ppo ppo(model, PpoConfig{});
  TrainingState state = MakeTrainingState(model, 1, 1e-3);
  RolloutBuffer buffer(envs, 1, model.actor_input_size(), model.critic_input_size(), model.action_size(),
                       model.velocity_size());
  buffer.actor_obs.setConstant(0.3f);
  buffer.critic_obs.setConstant(-0.2f);
  for (auto _ : bench) ppo.Act(&state, &buffer, 0);
  bench.SetItemsProcessed(bench.iterations() * envs);
}
BENCHMARK(PpoAct)->ArgNames({"envs"})->Arg(1)->Arg(24)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
