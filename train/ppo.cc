#include "train/ppo.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "common/error.h"
#include "train/gae.h"
#include "train/gaussian.h"
#include "train/minibatch.h"

namespace locobench::train {
namespace {

// Losses summed over a chunk (divided by the minibatch size at the end): surrogate, value, estimator, KL, clipped.
enum LossIndex { kSurrogate, kValue, kEstimator, kKl, kClipped, kNumLosses };

}  // namespace

Ppo::Ppo(const ActorCritic& model, const PpoConfig& config) : model_(model), config_(config) {
  LOCO_DEMAND(config.epochs > 0 && config.minibatches > 0, "PPO needs epochs and minibatches");
}

void Ppo::Act(TrainingState* state, RolloutBuffer* buffer, int t) const {
  ActorPass pass;
  model_.ActorForward(state->theta, buffer->StepBlock(buffer->actor_obs, t), &pass);
  const Eigen::VectorXf log_std = model_.log_std(state->theta);
  const Eigen::MatrixXf actions = SampleGaussian(pass.mean(), log_std, &state->rng);
  buffer->StepBlock(buffer->actions, t) = actions;
  buffer->StepBlock(buffer->action_mean, t) = pass.mean();
  buffer->action_log_std = log_std;
  buffer->StepBlock(buffer->log_probs, t) = GaussianLogProb(actions, pass.mean(), log_std);
  buffer->StepBlock(buffer->values, t) = Values(*state, buffer->StepBlock(buffer->critic_obs, t));
}

Eigen::VectorXf Ppo::Values(const TrainingState& state, const Eigen::MatrixXf& critic_obs) const {
  MlpActivations critic;
  model_.CriticForward(state.theta, critic_obs, &critic);
  return critic.output().row(0).transpose();
}

Eigen::MatrixXf Ppo::MeanActions(const Eigen::VectorXf& theta, const Eigen::MatrixXf& actor_obs) const {
  ActorPass pass;
  model_.ActorForward(theta, actor_obs, &pass);
  return pass.mean();
}

MinibatchLoss PpoMinibatchLoss(const ActorCritic& model, const PpoConfig& config, const Eigen::VectorXf& theta,
                               const RolloutBuffer& buffer, const GaeResult& gae, const std::vector<int>& idx) {
  const int batch = static_cast<int>(idx.size());
  const int log_std_at = model.log_std_offset();
  const int actions = model.action_size();
  const float clip = static_cast<float>(config.clip);
  const Eigen::VectorXf log_std = model.log_std(theta);
  const Eigen::ArrayXf inv_var = (-2.0f * log_std.array()).exp();
  const float inv_batch = 1.0f / static_cast<float>(batch);

  // Activations are reused between the chunks of one worker: reallocating them every chunk costs page faults.
  struct Scratch {
    ActorPass pass;
    MlpActivations critic;
  };
  std::vector<Scratch> scratch(static_cast<size_t>(ChunkWorkers(batch, config.num_threads)));
  auto chunk = [&](int worker, int begin, int count, Eigen::VectorXf* gradient, Eigen::VectorXd* losses) {
    const std::vector<int> cols(idx.begin() + begin, idx.begin() + begin + count);
    const Eigen::MatrixXf a = buffer.actions(Eigen::all, cols);
    ActorPass& pass = scratch[static_cast<size_t>(worker)].pass;
    model.ActorForward(theta, buffer.actor_obs(Eigen::all, cols), &pass);
    const Eigen::MatrixXf& mu = pass.mean();
    const Eigen::VectorXf log_prob = GaussianLogProb(a, mu, log_std);
    (*losses)(kKl) += GaussianKl(buffer.action_mean(Eigen::all, cols), buffer.action_log_std, mu, log_std)
                          .cast<double>()
                          .sum();

    // Surrogate: d loss / d log π per sample.
    Eigen::VectorXf d_log_prob(count);
    for (int j = 0; j < count; ++j) {
      const int i = cols[static_cast<size_t>(j)];
      const float advantage = gae.advantages(i);
      const float ratio = std::exp(log_prob(j) - buffer.log_probs(i));
      const float clipped = std::clamp(ratio, 1.0f - clip, 1.0f + clip);
      const float unclipped_loss = -advantage * ratio, clipped_loss = -advantage * clipped;
      (*losses)(kSurrogate) += std::max(unclipped_loss, clipped_loss);
      (*losses)(kClipped) += std::abs(ratio - 1.0f) > clip ? 1.0 : 0.0;
      const bool gradient_flows = unclipped_loss >= clipped_loss || ratio == clipped;
      d_log_prob(j) = gradient_flows ? -advantage * ratio * inv_batch : 0.0f;
    }
    // d log π / dμ = (a − μ)/σ²,  d log π / d log σ = ((a − μ)/σ)² − 1.
    const Eigen::ArrayXXf diff = (a - mu).array();
    const Eigen::MatrixXf d_mean = ((diff.colwise() * inv_var).rowwise() * d_log_prob.array().transpose()).matrix();
    gradient->segment(log_std_at, actions) +=
        (((diff.square().colwise() * inv_var) - 1.0f).rowwise() * d_log_prob.array().transpose())
            .rowwise()
            .sum()
            .matrix();

    // Estimator: mean over all components of (v̂ − v)².
    Eigen::MatrixXf d_velocity;
    if (config.estimator_loss_coef > 0.0) {
      const Eigen::MatrixXf error = pass.estimated_velocity() - buffer.true_velocity(Eigen::all, cols);
      (*losses)(kEstimator) += error.cast<double>().squaredNorm() / static_cast<double>(error.rows());
      d_velocity = (2.0f * static_cast<float>(config.estimator_loss_coef) * inv_batch /
                    static_cast<float>(error.rows())) * error;
    }
    model.ActorBackward(theta, pass, d_mean, d_velocity, gradient);

    // Value loss, clipped around the rollout's values.
    MlpActivations& critic = scratch[static_cast<size_t>(worker)].critic;
    model.CriticForward(theta, buffer.critic_obs(Eigen::all, cols), &critic);
    Eigen::MatrixXf d_value(1, count);
    const float value_scale = 2.0f * static_cast<float>(config.value_loss_coef) * inv_batch;
    for (int j = 0; j < count; ++j) {
      const int i = cols[static_cast<size_t>(j)];
      const float v = critic.output()(0, j), v_old = buffer.values(i), ret = gae.returns(i);
      const float loss = (v - ret) * (v - ret);
      if (!config.clipped_value_loss) {
        (*losses)(kValue) += loss;
        d_value(0, j) = value_scale * (v - ret);
        continue;
      }
      const float step = std::clamp(v - v_old, -clip, clip);
      const float v_clipped = v_old + step;
      const float loss_clipped = (v_clipped - ret) * (v_clipped - ret);
      (*losses)(kValue) += std::max(loss, loss_clipped);
      if (loss >= loss_clipped) {
        d_value(0, j) = value_scale * (v - ret);
      } else {
        d_value(0, j) = step == v - v_old ? value_scale * (v_clipped - ret) : 0.0f;
      }
    }
    model.CriticBackward(theta, critic, d_value, gradient);
  };
  ChunkSums sums = SumOverChunks(batch, model.num_parameters(), kNumLosses, config.num_threads, chunk);
  // Entropy bonus −entropy_coef·H: dH/d log σ_i = 1.
  sums.gradient.segment(log_std_at, actions).array() -= static_cast<float>(config.entropy_coef);

  MinibatchLoss out;
  out.surrogate = sums.losses(kSurrogate) / batch;
  out.value = sums.losses(kValue) / batch;
  out.estimator = sums.losses(kEstimator) / batch;
  out.kl = sums.losses(kKl) / batch;
  out.clip_fraction = sums.losses(kClipped) / batch;
  out.entropy = GaussianEntropy(log_std);
  out.total = out.surrogate + config.value_loss_coef * out.value - config.entropy_coef * out.entropy +
              config.estimator_loss_coef * out.estimator;
  out.gradient = std::move(sums.gradient);
  return out;
}

PpoStats Ppo::Update(TrainingState* state, const RolloutBuffer& buffer, const Eigen::MatrixXf& last_critic_obs) const {
  const Eigen::VectorXf last_values = Values(*state, last_critic_obs);
  GaeResult gae = ComputeGae(buffer.rewards, buffer.values, buffer.dones, last_values, buffer.num_envs(),
                             config_.gamma, config_.lambda);
  NormalizeAdvantages(&gae.advantages);

  const int batch = buffer.size() / config_.minibatches;
  LOCO_DEMAND(batch > 1, "fewer samples than minibatches");
  const std::vector<int> order = ShuffledIndices(batch * config_.minibatches, &state->rng);
  PpoStats stats;
  for (int epoch = 0; epoch < config_.epochs; ++epoch) {
    for (int mb = 0; mb < config_.minibatches; ++mb) {
      const std::vector<int> cols(order.begin() + mb * batch, order.begin() + (mb + 1) * batch);
      MinibatchLoss loss = PpoMinibatchLoss(model_, config_, state->theta, buffer, gae, cols);
      if (config_.desired_kl > 0.0) {
        if (loss.kl > 2.0 * config_.desired_kl) {
          state->learning_rate = std::max(config_.min_learning_rate, state->learning_rate / 1.5);
        } else if (loss.kl < 0.5 * config_.desired_kl && loss.kl > 0.0) {
          state->learning_rate = std::min(config_.max_learning_rate, state->learning_rate * 1.5);
        }
      }
      stats.actor_grad_norm += ClipGradientNorm(&loss.gradient, 0, model_.critic_offset(), config_.max_grad_norm);
      stats.critic_grad_norm +=
          ClipGradientNorm(&loss.gradient, model_.critic_offset(), model_.num_parameters(), config_.max_grad_norm);
      AdamStep(loss.gradient, state->learning_rate, config_.adam, &state->adam, &state->theta);
      stats.surrogate_loss += loss.surrogate;
      stats.value_loss += loss.value;
      stats.estimator_loss += loss.estimator;
      stats.kl += loss.kl;
      stats.clip_fraction += loss.clip_fraction;
      stats.entropy += loss.entropy;
    }
  }
  const double updates = config_.epochs * config_.minibatches;
  for (double* s : {&stats.surrogate_loss, &stats.value_loss, &stats.estimator_loss, &stats.kl, &stats.clip_fraction,
                    &stats.entropy, &stats.actor_grad_norm, &stats.critic_grad_norm}) {
    *s /= updates;
  }
  stats.learning_rate = state->learning_rate;
  stats.mean_return = gae.returns.cast<double>().mean();
  state->iteration += 1;
  state->samples += buffer.size();
  return stats;
}

}  // namespace locobench::train
