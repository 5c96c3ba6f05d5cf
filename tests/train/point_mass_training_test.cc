// PPO end to end on a trivial task, pure C++: point masses pushed towards a target. With a fixed seed the return
// improves over 20 iterations; training N iterations, checkpointing and resuming for M gives the same bits as N + M
// uninterrupted iterations.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>

#include "tests/temp_dir.h"
#include "train/checkpoint.h"
#include "train/ppo.h"

namespace locobench::train {
namespace {

namespace fs = std::filesystem;

// E point masses in the plane: a ∈ [−1, 1]² is a force, damping 0.5, dt 0.1 s, 40-step episodes (time-outs).
// Actor input: [p − target, v] (the "history", one frame) and the target (the "command"); the estimator learns v.
// Reward: exp(−|p − target|²/0.5), scaled by dt.
class PointMasses {
 public:
  static constexpr double kDt = 0.1;
  static constexpr int kEpisodeSteps = 40;

  explicit PointMasses(int envs, std::uint64_t seed) : rng_(seed), p_(2, envs), v_(2, envs), target_(2, envs) {
    steps_.assign(static_cast<size_t>(envs), 0);
    for (int e = 0; e < envs; ++e) Reset(e);
  }
  int envs() const { return static_cast<int>(p_.cols()); }

  void Observe(Eigen::Ref<Eigen::MatrixXf> actor_obs, Eigen::Ref<Eigen::MatrixXf> critic_obs,
               Eigen::Ref<Eigen::MatrixXf> velocity) const {
    actor_obs.topRows(2) = (p_ - target_).cast<float>();
    actor_obs.middleRows(2, 2) = v_.cast<float>();
    actor_obs.bottomRows(2) = target_.cast<float>();
    critic_obs = actor_obs;
    velocity = v_.cast<float>();
  }

  // Applies actions; returns rewards, dones and time-outs; resets finished environments.
  void Step(const Eigen::MatrixXf& actions, Eigen::VectorXf* rewards, Eigen::VectorXf* dones,
            Eigen::VectorXf* time_outs) {
    for (int e = 0; e < envs(); ++e) {
      const Eigen::Vector2d force = actions.col(e).cast<double>().cwiseMax(-1.0).cwiseMin(1.0);
      v_.col(e) += kDt * (force - 0.5 * v_.col(e));
      p_.col(e) += kDt * v_.col(e);
      (*rewards)(e) = static_cast<float>(kDt * std::exp(-(p_.col(e) - target_.col(e)).squaredNorm() / 0.5));
      const bool timed_out = ++steps_[static_cast<size_t>(e)] >= kEpisodeSteps;
      (*dones)(e) = timed_out ? 1.0f : 0.0f;
      (*time_outs)(e) = (*dones)(e);
      if (timed_out) Reset(e);
    }
  }

  // The caller state of a checkpoint: everything but the generator.
  std::string Save() const {
    std::string out;
    for (const Eigen::MatrixXd* m : {&p_, &v_, &target_}) {
      out.append(reinterpret_cast<const char*>(m->data()), sizeof(double) * static_cast<size_t>(m->size()));
    }
    out.append(reinterpret_cast<const char*>(steps_.data()), sizeof(int) * steps_.size());
    return out;
  }
  void Load(const std::string& state, const Rng& rng) {
    const char* at = state.data();
    for (Eigen::MatrixXd* m : {&p_, &v_, &target_}) {
      std::memcpy(m->data(), at, sizeof(double) * static_cast<size_t>(m->size()));
      at += sizeof(double) * static_cast<size_t>(m->size());
    }
    std::memcpy(steps_.data(), at, sizeof(int) * steps_.size());
    rng_ = rng;
  }
  const Rng& rng() const { return rng_; }

 private:
  void Reset(int e) {
    // One draw per statement (argument order is unspecified: GCC and clang differ); y first, as measured.
    const double y = rng_.Uniform(-1.5, 1.5);
    p_.col(e) = Eigen::Vector2d(rng_.Uniform(-1.5, 1.5), y);
    v_.col(e).setZero();
    const double target_y = rng_.Uniform(-0.5, 0.5);
    target_.col(e) = Eigen::Vector2d(rng_.Uniform(-0.5, 0.5), target_y);
    steps_[static_cast<size_t>(e)] = 0;
  }
  Rng rng_;
  Eigen::MatrixXd p_, v_, target_;
  std::vector<int> steps_;
};

ActorCriticConfig PointMassNetworks() {
  ActorCriticConfig c;
  c.actor.proprio_size = 4;
  c.actor.history_frames = 1;
  c.actor.command_size = 2;
  c.actor.gait_size = 0;
  c.actor.latent_size = 8;
  c.actor.velocity_size = 2;
  c.actor.action_size = 2;
  c.actor.encoder_hidden = {32};
  c.actor.estimator_hidden = {32};
  c.actor.actor_hidden = {32, 32};
  c.critic_input_size = 6;
  c.critic_hidden = {64, 64};
  return c;
}

constexpr int kEnvs = 16, kSteps = 32;

struct TrainingRun {
  ActorCritic model{PointMassNetworks()};
  Ppo ppo{model, PpoConfig{}};
  TrainingState state = MakeTrainingState(model, 42, 1e-3);
  PointMasses env{kEnvs, 7};
  std::vector<double> mean_rewards;  // per iteration, the environment's reward per step (no bootstrap)

  void Iterate(int iterations) {
    RolloutBuffer buffer(kEnvs, kSteps, model.actor_input_size(), model.critic_input_size(), 2, 2);
    Eigen::VectorXf rewards(kEnvs), dones(kEnvs), time_outs(kEnvs);
    for (int it = 0; it < iterations; ++it) {
      double sum = 0.0;
      for (int t = 0; t < kSteps; ++t) {
        env.Observe(buffer.StepBlock(buffer.actor_obs, t), buffer.StepBlock(buffer.critic_obs, t),
                    buffer.StepBlock(buffer.true_velocity, t));
        ppo.Act(&state, &buffer, t);
        env.Step(buffer.StepBlock(buffer.actions, t), &rewards, &dones, &time_outs);
        sum += rewards.cast<double>().sum();
        buffer.RecordStep(t, rewards, dones, time_outs, ppo.config().gamma);
      }
      Eigen::MatrixXf last_actor(model.actor_input_size(), kEnvs), last_critic(6, kEnvs), last_velocity(2, kEnvs);
      env.Observe(last_actor, last_critic, last_velocity);
      ppo.Update(&state, buffer, last_critic);
      mean_rewards.push_back(sum / (kEnvs * kSteps * PointMasses::kDt));
    }
  }
};

TEST(PointMassTrainingTest, ReturnImprovesOverTwentyIterations) {
  TrainingRun run;
  run.Iterate(20);
  const double first = run.mean_rewards.front();
  const double last = (run.mean_rewards[17] + run.mean_rewards[18] + run.mean_rewards[19]) / 3.0;
  // Measured with this seed: 0.16 in the first iteration, 0.70 over the last three (1 is sitting on the target).
  EXPECT_GT(last, first + 0.3) << "first " << first << ", last three " << last;
  EXPECT_EQ(run.state.iteration, 20);
  EXPECT_EQ(run.state.samples, 20 * kEnvs * kSteps);
}

TEST(PointMassTrainingTest, ResumeFromACheckpointEqualsAnUninterruptedRun) {
  const fs::path dir = locobench::testing::UniqueTempDir("point_mass_resume");
  const std::string path = (dir / "checkpoint.bin").string();

  TrainingRun uninterrupted;
  uninterrupted.Iterate(5);

  TrainingRun first;
  first.Iterate(3);
  WriteCheckpoint(path, Checkpoint{first.state, {first.env.rng()}, first.env.Save()});
  TrainingRun resumed;  // a fresh process: built from the same config, then loaded
  const Checkpoint c = ReadCheckpoint(path);
  resumed.state = c.state;
  resumed.env.Load(c.caller_state, c.generators.at(0));
  resumed.Iterate(2);

  EXPECT_EQ(resumed.state.theta, uninterrupted.state.theta);
  EXPECT_EQ(resumed.state.adam.m, uninterrupted.state.adam.m);
  EXPECT_EQ(resumed.state.adam.v, uninterrupted.state.adam.v);
  EXPECT_EQ(resumed.state.learning_rate, uninterrupted.state.learning_rate);
  EXPECT_EQ(resumed.state.rng.State(), uninterrupted.state.rng.State());
  EXPECT_EQ(resumed.state.iteration, 5);
  EXPECT_EQ(resumed.env.Save(), uninterrupted.env.Save());
  EXPECT_EQ(resumed.mean_rewards[1], uninterrupted.mean_rewards[4]);
}

}  // namespace
}  // namespace locobench::train
