// Adam, gradient clipping, the Gaussian policy, GAE against hand computations, the actor-critic's and the PPO loss's
// gradients against finite differences, and the update's determinism.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "gradient_check.h"
#include "train/actor_critic.h"
#include "train/adam.h"
#include "train/gae.h"
#include "train/gaussian.h"
#include "train/ppo.h"

namespace locobench::train {
namespace {

TEST(AdamTest, FirstStepsMatchTorchFormula) {
  Eigen::VectorXf theta(2), gradient(2);
  theta << 1.0f, -2.0f;
  AdamState state = MakeAdamState(2);
  // Step 1: m̂ = g, v̂ = g², so the step is lr·g/(|g| + ε) = lr·sign(g).
  gradient << 0.5f, -4.0f;
  AdamStep(gradient, 0.1, AdamSettings{}, &state, &theta);
  EXPECT_NEAR(theta(0), 0.9f, 1e-6);
  EXPECT_NEAR(theta(1), -1.9f, 1e-6);
  // Step 2 by hand: m = 0.9·0.1·g1 + 0.1·g2 ..., with bias corrections 1 − 0.9², 1 − 0.999².
  Eigen::VectorXf g2(2);
  g2 << -1.0f, 2.0f;
  AdamStep(g2, 0.1, AdamSettings{}, &state, &theta);
  for (int i = 0; i < 2; ++i) {
    const double m = 0.9 * 0.1 * gradient(i) + 0.1 * g2(i);
    const double v = 0.999 * 0.001 * gradient(i) * gradient(i) + 0.001 * g2(i) * g2(i);
    const double step = 0.1 * (m / (1 - 0.81)) / (std::sqrt(v / (1 - 0.999 * 0.999)) + 1e-8);
    const double first = i == 0 ? 0.9 : -1.9;
    EXPECT_NEAR(theta(i), first - step, 1e-5) << i;
  }
  EXPECT_EQ(state.steps, 2);
}

TEST(AdamTest, ARangeStepMovesOnlyThatRangeAsAnOptimiserOfItAlone) {
  Eigen::VectorXf theta = Eigen::VectorXf::LinSpaced(4, 1.0f, 4.0f), gradient(4);
  AdamState state = MakeAdamState(4);
  gradient << 1.0f, -2.0f, 0.5f, 3.0f;
  AdamStep(gradient, 0.1, AdamSettings{}, &state, &theta);  // every moment is non-zero now
  const Eigen::VectorXf after_full = theta, m_full = state.m, v_full = state.v;
  // A zero gradient on [0, 2): a full step would still move those parameters (their first moment decays).
  gradient << 0.0f, 0.0f, -1.0f, 1.0f;
  Eigen::VectorXf theta_full = theta;
  AdamState state_full = state;
  AdamStep(gradient, 0.1, AdamSettings{}, &state_full, &theta_full);
  EXPECT_NE(theta_full(0), after_full(0));
  AdamStep(gradient, 0.1, AdamSettings{}, &state, &theta, 2, 4);
  EXPECT_EQ(theta.head(2), after_full.head(2));
  EXPECT_EQ(state.m.head(2), m_full.head(2));
  EXPECT_EQ(state.v.head(2), v_full.head(2));
  // [2, 4) takes exactly the full step's values (same step count, same moments there).
  EXPECT_EQ(theta.tail(2), theta_full.tail(2));
  EXPECT_EQ(state.m.tail(2), state_full.m.tail(2));
  EXPECT_EQ(state.steps, 2);
  EXPECT_EQ(state.segment_begin, (std::vector<int>{0, 2}));
  EXPECT_EQ(state.segment_steps, (std::vector<std::int64_t>{1, 2}));
}

TEST(AdamTest, AGroupFirstSteppedLateStartsAtItsOwnFirstStep) {
  // torch skips a parameter without a gradient, step count included: a group trained only from step 301 on takes
  // the size of a first step, lr·sign(g), not lr·m̂/√v̂ with t = 301 (which is 0.1/√(0.001/(1 − 0.999³⁰¹)) ≈ 1.6 × lr).
  Eigen::VectorXf theta = Eigen::VectorXf::Zero(4), gradient(4);
  AdamState state = MakeAdamState(4);
  gradient << 1.0f, -1.0f, 0.0f, 0.0f;
  for (int k = 0; k < 300; ++k) AdamStep(gradient, 1e-3, AdamSettings{}, &state, &theta, 0, 2);
  EXPECT_EQ(theta.tail(2), Eigen::Vector2f::Zero());
  gradient << 0.0f, 0.0f, 2.0f, -0.5f;
  AdamStep(gradient, 1e-3, AdamSettings{}, &state, &theta, 2, 4);
  EXPECT_NEAR(theta(2), -1e-3, 1e-8);  // float32 rounding; a shared t would give 1.6e-3
  EXPECT_NEAR(theta(3), 1e-3, 1e-8);
  EXPECT_EQ(state.segment_steps, (std::vector<std::int64_t>{300, 1}));
  // A step of everything: each group advances its own count; equal counts merge back into one segment.
  AdamStep(gradient, 1e-3, AdamSettings{}, &state, &theta);
  EXPECT_EQ(state.segment_steps, (std::vector<std::int64_t>{301, 2}));
  for (int k = 0; k < 299; ++k) AdamStep(gradient, 1e-3, AdamSettings{}, &state, &theta, 2, 4);
  EXPECT_EQ(state.segment_begin, (std::vector<int>{0}));
  EXPECT_EQ(state.segment_steps, (std::vector<std::int64_t>{301}));
  EXPECT_EQ(state.steps, 601);
}

TEST(AdamTest, ClipGradientNormScalesOnlyTheRangeAndOnlyWhenAbove) {
  Eigen::VectorXf g(4);
  g << 3.0f, 4.0f, 10.0f, 0.1f;
  EXPECT_NEAR(ClipGradientNorm(&g, 0, 2, 1.0), 5.0, 1e-9);
  EXPECT_NEAR(g.head(2).norm(), 1.0f, 1e-5);
  EXPECT_EQ(g(2), 10.0f);
  EXPECT_NEAR(ClipGradientNorm(&g, 3, 4, 1.0), 0.1, 1e-7);
  EXPECT_EQ(g(3), 0.1f);  // below the limit: untouched
}

TEST(GaussianTest, LogProbEntropyAndKlMatchClosedForms) {
  Eigen::MatrixXf a(2, 1), mu(2, 1);
  a << 0.5f, -1.0f;
  mu << 0.0f, 0.0f;
  Eigen::VectorXf log_std(2);
  log_std << std::log(0.5f), 0.0f;
  const double expected = -0.5 * (1.0 * 1.0 + 1.0) - std::log(0.5) - std::log(2 * M_PI);
  EXPECT_NEAR(GaussianLogProb(a, mu, log_std)(0), expected, 1e-5);
  EXPECT_NEAR(GaussianEntropy(log_std), 2 * 0.5 * std::log(2 * M_PI * M_E) + std::log(0.5), 1e-6);
  // KL of a distribution with itself is 0 (up to rsl_rl's 1e-5 inside the log); a shifted mean gives Δμ²/2σ².
  EXPECT_NEAR(GaussianKl(mu, log_std, mu, log_std)(0), 0.0, 3e-5);
  Eigen::MatrixXf shifted = mu;
  shifted(1, 0) = 0.3f;
  EXPECT_NEAR(GaussianKl(mu, log_std, shifted, log_std)(0), 0.045, 3e-5);
}

TEST(GaussianTest, SamplesHaveTheRequestedMomentsAndRepeatWithTheSeed) {
  Eigen::MatrixXf mu = Eigen::MatrixXf::Constant(1, 20000, 0.25f);
  Eigen::VectorXf log_std = Eigen::VectorXf::Constant(1, std::log(0.3f));
  Rng r1(5), r2(5);
  const Eigen::MatrixXf s = SampleGaussian(mu, log_std, &r1);
  EXPECT_EQ(s, SampleGaussian(mu, log_std, &r2));
  const double mean = s.cast<double>().mean();
  const double var = (s.cast<double>().array() - mean).square().mean();
  EXPECT_NEAR(mean, 0.25, 0.01);
  EXPECT_NEAR(std::sqrt(var), 0.3, 0.01);
}

TEST(GaeTest, MatchesAHandComputationWithATerminationAndABootstrap) {
  // Two environments, three steps; env 0 ends at step 1 (done), env 1 runs through and is bootstrapped by V_T.
  const double g = 0.9, l = 0.5;
  Eigen::VectorXf rewards(6), values(6), dones(6), last(2);
  rewards << 1, 2, 3, 4, 5, 6;  // sample t·2 + e
  values << 0.5, 1.0, 1.5, 2.0, 2.5, 3.0;
  dones << 0, 0, 1, 0, 0, 0;
  last << 10, 20;
  const GaeResult r = ComputeGae(rewards, values, dones, last, 2, g, l);
  // env 0: t=2: δ = 5 + .9·10 − 2.5 = 11.5 → A2 = 11.5. t=1 (done): δ = 3 − 1.5 = 1.5, A1 = 1.5.
  //        t=0: δ = 1 + .9·1.5 − .5 = 1.85, A0 = 1.85 + .45·1.5 = 2.525.
  // env 1: t=2: δ = 6 + 18 − 3 = 21; t=1: δ = 4 + .9·3 − 2 = 4.7, A = 4.7 + .45·21 = 14.15;
  //        t=0: δ = 2 + .9·2 − 1 = 2.8, A = 2.8 + .45·14.15 = 9.1675.
  const float expected_adv[6] = {2.525f, 9.1675f, 1.5f, 14.15f, 11.5f, 21.0f};
  for (int i = 0; i < 6; ++i) {
    EXPECT_NEAR(r.advantages(i), expected_adv[i], 1e-5) << i;
    EXPECT_NEAR(r.returns(i), expected_adv[i] + values(i), 1e-5) << i;
  }
}

TEST(GaeTest, TimeOutBootstrapIsAddedToTheRewardWhenRecorded) {
  RolloutBuffer buffer(2, 1, 1, 1, 1, 1);
  buffer.values << 4.0f, 8.0f;
  Eigen::VectorXf rewards(2), dones(2), time_outs(2);
  rewards << 1.0f, 1.0f;
  dones << 1.0f, 1.0f;      // both reset
  time_outs << 1.0f, 0.0f;  // env 0 ran out of time, env 1 fell
  buffer.RecordStep(0, rewards, dones, time_outs, 0.99);
  EXPECT_FLOAT_EQ(buffer.rewards(0), 1.0f + 0.99f * 4.0f);
  EXPECT_FLOAT_EQ(buffer.rewards(1), 1.0f);
}

TEST(GaeTest, NormalisationUsesTheUnbiasedStd) {
  Eigen::VectorXf a(4);
  a << 1, 2, 3, 4;
  NormalizeAdvantages(&a);
  const double std = std::sqrt(5.0 / 3.0);
  EXPECT_NEAR(a(0), -1.5 / (std + 1e-8), 1e-6);
  EXPECT_NEAR(a.sum(), 0.0, 1e-6);
}

// A small actor-critic of the paper's structure (history, encoder, estimator, actor, critic).
ActorCriticConfig SmallConfig() {
  ActorCriticConfig c;
  c.actor.proprio_size = 4;
  c.actor.history_frames = 2;
  c.actor.command_size = 2;
  c.actor.gait_size = 1;
  c.actor.latent_size = 3;
  c.actor.velocity_size = 2;
  c.actor.action_size = 3;
  c.actor.encoder_hidden = {6};
  c.actor.estimator_hidden = {5};
  c.actor.actor_hidden = {7, 4};
  c.critic_input_size = 6;
  c.critic_hidden = {8};
  c.initial_std = 0.6;
  return c;
}

void Fill(Eigen::MatrixXf* m, Rng* rng, double scale) {
  *m = testing::RandomMatrix(static_cast<int>(m->rows()), static_cast<int>(m->cols()), rng, scale);
}

TEST(ActorCriticTest, LayoutGroupsAndExportRoundTrip) {
  const ActorCritic model(SmallConfig());
  EXPECT_EQ(model.actor_input_size(), 4 * 2 + 2 + 1);
  EXPECT_EQ(model.encoder().offset(), 0);
  EXPECT_EQ(model.estimator().offset(), model.encoder().end());
  EXPECT_EQ(model.actor().offset(), model.estimator().end());
  EXPECT_EQ(model.log_std_offset(), model.actor().end());
  EXPECT_EQ(model.critic_offset(), model.log_std_offset() + 3);
  EXPECT_EQ(model.actor().input_size(), 3 + 2 + 2 + 1);  // [h, v̂, command, gait]
  Rng rng(1);
  const Eigen::VectorXf theta = model.Initialize(&rng);
  EXPECT_NEAR(model.log_std(theta)(0), std::log(0.6f), 1e-7);
  Eigen::VectorXf copy = Eigen::VectorXf::Zero(theta.size());
  model.SetFromAsk1ActorWeights(model.ToAsk1ActorWeights(theta), &copy);
  EXPECT_EQ(copy.head(model.log_std_offset()), theta.head(model.log_std_offset()));
}

TEST(ActorCriticTest, ActorGradientMatchesFiniteDifferencesAndStopsAtTheEstimator) {
  const ActorCritic model(SmallConfig());
  Rng rng(4);
  const Eigen::VectorXf theta = model.Initialize(&rng);
  Eigen::MatrixXf obs(model.actor_input_size(), 5), c_mean(3, 5), c_vel(2, 5);
  Fill(&obs, &rng, 1.5);
  Fill(&c_mean, &rng, 1.0);
  Fill(&c_vel, &rng, 1.0);
  auto loss = [&](const Eigen::VectorXf& t, bool with_velocity) {
    ActorPass p;
    model.ActorForward(t, obs, &p);
    double l = p.mean().cwiseProduct(c_mean).sum();
    if (with_velocity) l += p.estimated_velocity().cwiseProduct(c_vel).sum();
    return l;
  };
  ActorPass pass;
  model.ActorForward(theta, obs, &pass);
  // Only the mean's loss: the estimator gets no gradient (v̂ is a stopped input), the encoder and actor do.
  Eigen::VectorXf g = Eigen::VectorXf::Zero(theta.size());
  model.ActorBackward(theta, pass, c_mean, Eigen::MatrixXf(), &g);
  EXPECT_EQ(g.segment(model.estimator().offset(), model.estimator().num_parameters()).norm(), 0.0f);
  EXPECT_GT(g.segment(model.encoder().offset(), model.encoder().num_parameters()).norm(), 0.0f);
  const std::vector<int> encoder_and_actor = [&] {
    auto v = testing::SpreadIndices(model.encoder().offset(), model.encoder().end(), 60);
    auto w = testing::SpreadIndices(model.actor().offset(), model.actor().end(), 60);
    v.insert(v.end(), w.begin(), w.end());
    return v;
  }();
  testing::ExpectGradientMatches([&](const Eigen::VectorXf& t) { return loss(t, false); }, theta, g,
                                 encoder_and_actor);
  // With the velocity loss the estimator's gradient is exactly that loss's.
  Eigen::VectorXf g2 = Eigen::VectorXf::Zero(theta.size());
  model.ActorBackward(theta, pass, c_mean, c_vel, &g2);
  auto velocity_only = [&](const Eigen::VectorXf& t) {
    ActorPass p;
    model.ActorForward(t, obs, &p);
    return static_cast<double>(p.estimated_velocity().cwiseProduct(c_vel).sum());
  };
  testing::ExpectGradientMatches(velocity_only, theta, g2,
                                 testing::SpreadIndices(model.estimator().offset(), model.estimator().end(), 80));
}

// A rollout of the small model with random content, acted by the policy itself.
struct SmallRollout {
  ActorCritic model{SmallConfig()};
  PpoConfig config;
  TrainingState state = MakeTrainingState(model, 9, 1e-3);
  RolloutBuffer buffer;
  explicit SmallRollout(int steps = 16) : buffer(4, steps, model.actor_input_size(), model.critic_input_size(), 3, 2) {
    Rng rng(21);
    Fill(&buffer.actor_obs, &rng, 1.0);
    Fill(&buffer.critic_obs, &rng, 1.0);
    Fill(&buffer.true_velocity, &rng, 0.5);
    const Ppo ppo(model, config);
    for (int t = 0; t < steps; ++t) {
      ppo.Act(&state, &buffer, t);
      Eigen::VectorXf r(4), d = Eigen::VectorXf::Zero(4), to = Eigen::VectorXf::Zero(4);
      for (int e = 0; e < 4; ++e) r(e) = static_cast<float>(rng.Uniform(-1.0, 1.0));
      if (t == 7) d(1) = 1.0f;
      buffer.RecordStep(t, r, d, to, config.gamma);
    }
  }
};

TEST(PpoTest, MinibatchLossGradientMatchesFiniteDifferences) {
  SmallRollout r;
  GaeResult gae = ComputeGae(r.buffer.rewards, r.buffer.values, r.buffer.dones, Eigen::VectorXf::Zero(4), 4,
                             r.config.gamma, r.config.lambda);
  NormalizeAdvantages(&gae.advantages);
  std::vector<int> cols(r.buffer.size());
  std::iota(cols.begin(), cols.end(), 0);
  // Away from the rollout's parameters so that some ratios and values are clipped: the check covers both branches.
  Eigen::VectorXf theta = r.state.theta;
  Rng rng(8);
  for (Eigen::Index i = 0; i < theta.size(); ++i) theta(i) += static_cast<float>(rng.Uniform(-0.1, 0.1));
  const MinibatchLoss at = PpoMinibatchLoss(r.model, r.config, theta, r.buffer, gae, cols);
  EXPECT_GT(at.clip_fraction, 0.0);
  EXPECT_GT(at.estimator, 0.0);
  auto total = [&](const Eigen::VectorXf& t) {
    return PpoMinibatchLoss(r.model, r.config, t, r.buffer, gae, cols).total;
  };
  // v̂ is a stopped-gradient input of the actor: the estimator's parameters follow the estimator loss alone.
  auto estimator = [&](const Eigen::VectorXf& t) {
    return r.config.estimator_loss_coef * PpoMinibatchLoss(r.model, r.config, t, r.buffer, gae, cols).estimator;
  };
  const Mlp& est = r.model.estimator();
  std::vector<int> others = testing::SpreadIndices(0, est.offset(), 100);
  const auto rest = testing::SpreadIndices(est.end(), static_cast<int>(theta.size()), 250);
  others.insert(others.end(), rest.begin(), rest.end());
  // Small steps keep the clip regions' boundaries out of the differences.
  testing::ExpectGradientMatches(total, theta, at.gradient, others, 1e-3f, 1e-3, 3e-2);
  testing::ExpectGradientMatches(estimator, theta, at.gradient, testing::SpreadIndices(est.offset(), est.end(), 60),
                                 1e-3f, 1e-3, 3e-2);
}

TEST(PpoTest, UpdateIsDeterministicForAnyNumberOfThreads) {
  // 4 × 600 samples: minibatches of 600 columns, two gradient chunks shared by the threads.
  SmallRollout a(600), b(600);
  b.config.num_threads = 3;
  const Eigen::MatrixXf last = a.buffer.critic_obs.leftCols(4);
  const PpoStats sa = Ppo(a.model, a.config).Update(&a.state, a.buffer, last);
  const PpoStats sb = Ppo(b.model, b.config).Update(&b.state, b.buffer, last);
  EXPECT_EQ(a.state.theta, b.state.theta);
  EXPECT_EQ(a.state.adam.v, b.state.adam.v);
  EXPECT_EQ(sa.kl, sb.kl);
  EXPECT_EQ(a.state.iteration, 1);
  EXPECT_EQ(a.state.samples, 2400);
  EXPECT_EQ(a.state.adam.steps, 20);  // 5 epochs × 4 minibatches
}

TEST(PpoTest, LearningRateAdaptsToTheKlTarget) {
  SmallRollout r;
  // Any KL overshoots (even 0 steps give rsl_rl's log(1 + 1e-5) per dimension): every minibatch divides by 1.5.
  r.config.desired_kl = 1e-9;
  r.config.epochs = 2;
  r.config.minibatches = 2;
  const Ppo ppo(r.model, r.config);
  ppo.Update(&r.state, r.buffer, r.buffer.critic_obs.leftCols(4));
  EXPECT_NEAR(r.state.learning_rate, 1e-3 / std::pow(1.5, 4), 1e-12);
  SmallRollout q;
  q.config.desired_kl = 1e3;  // never reached: the rate grows by 1.5 per minibatch up to the 1e-2 cap
  Ppo(q.model, q.config).Update(&q.state, q.buffer, q.buffer.critic_obs.leftCols(4));
  EXPECT_NEAR(q.state.learning_rate, 1e-2, 1e-12);
}

}  // namespace
}  // namespace locobench::train
