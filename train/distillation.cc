#include "train/distillation.h"

#include <algorithm>

#include "common/error.h"
#include "train/gae.h"
#include "train/minibatch.h"

namespace locobench::train {
namespace {

enum { kAction, kEstimator, kNumLosses };

// Epochs × minibatches of `loss` with Adam on the parameters [begin, end) (the group the loss trains: the others keep
// their values even where Adam's moments from an earlier phase are not zero); the gradient groups are clipped as in
// PPO.
template <typename LossFn>
RegressionStats Regress(const ActorCritic& model, const RegressionConfig& config, int n, int begin, int end,
                        TrainingState* state, const LossFn& loss_of) {
  const int batch = n / config.minibatches;
  LOCO_DEMAND(batch > 1, "fewer samples than minibatches");
  const std::vector<int> order = ShuffledIndices(batch * config.minibatches, &state->rng);
  RegressionStats stats;
  for (int epoch = 0; epoch < config.epochs; ++epoch) {
    for (int mb = 0; mb < config.minibatches; ++mb) {
      const std::vector<int> cols(order.begin() + mb * batch, order.begin() + (mb + 1) * batch);
      RegressionLoss loss = loss_of(state->theta, cols);
      ClipGradientNorm(&loss.gradient, 0, model.critic_offset(), config.max_grad_norm);
      ClipGradientNorm(&loss.gradient, model.critic_offset(), model.num_parameters(), config.max_grad_norm);
      AdamStep(loss.gradient, state->learning_rate, config.adam, &state->adam, &state->theta, begin, end);
      stats.action_loss += loss.action;
      stats.estimator_loss += loss.estimator;
      stats.value_loss += loss.total - loss.action - config.estimator_loss_coef * loss.estimator;
    }
  }
  const double steps = config.epochs * config.minibatches;
  stats.action_loss /= steps;
  stats.estimator_loss /= steps;
  stats.value_loss /= steps;
  return stats;
}

}  // namespace

int ClipToActionRange(Eigen::MatrixXf* labels) {
  int clipped = 0;
  for (Eigen::Index i = 0; i < labels->size(); ++i) {
    float& x = labels->data()[i];
    if (x > 1.0f || x < -1.0f) {
      ++clipped;
      x = std::clamp(x, -1.0f, 1.0f);
    }
  }
  return clipped;
}

RegressionLoss BehaviourCloningLoss(const ActorCritic& model, const RegressionConfig& config,
                                    const Eigen::VectorXf& theta, const DistillationData& data,
                                    const std::vector<int>& idx) {
  const float inv_batch = 1.0f / static_cast<float>(idx.size());
  auto chunk = [&](int, int begin, int count, Eigen::VectorXf* gradient, Eigen::VectorXd* losses) {
    const std::vector<int> cols(idx.begin() + begin, idx.begin() + begin + count);
    ActorPass pass;
    model.ActorForward(theta, data.actor_obs(Eigen::all, cols), &pass);
    const Eigen::MatrixXf action_error = pass.mean() - data.teacher_actions(Eigen::all, cols);
    const auto actions = static_cast<float>(action_error.rows());
    (*losses)(kAction) += action_error.cast<double>().squaredNorm() / actions;
    const Eigen::MatrixXf d_mean = (2.0f * inv_batch / actions) * action_error;
    Eigen::MatrixXf d_velocity;
    if (config.estimator_loss_coef > 0.0) {
      const Eigen::MatrixXf error = pass.estimated_velocity() - data.true_velocity(Eigen::all, cols);
      const auto rows = static_cast<float>(error.rows());
      (*losses)(kEstimator) += error.cast<double>().squaredNorm() / rows;
      d_velocity = (2.0f * static_cast<float>(config.estimator_loss_coef) * inv_batch / rows) * error;
    }
    model.ActorBackward(theta, pass, d_mean, d_velocity, gradient);
  };
  ChunkSums sums = SumOverChunks(static_cast<int>(idx.size()), model.num_parameters(), kNumLosses,
                                 config.num_threads, chunk);
  RegressionLoss out;
  out.action = sums.losses(kAction) / static_cast<double>(idx.size());
  out.estimator = sums.losses(kEstimator) / static_cast<double>(idx.size());
  out.total = out.action + config.estimator_loss_coef * out.estimator;
  out.gradient = std::move(sums.gradient);
  return out;
}

RegressionLoss ValueRegressionLoss(const ActorCritic& model, const RegressionConfig& config,
                                   const Eigen::VectorXf& theta, const Eigen::MatrixXf& critic_obs,
                                   const Eigen::VectorXf& returns, const std::vector<int>& idx) {
  const float inv_batch = 1.0f / static_cast<float>(idx.size());
  auto chunk = [&](int, int begin, int count, Eigen::VectorXf* gradient, Eigen::VectorXd* losses) {
    const std::vector<int> cols(idx.begin() + begin, idx.begin() + begin + count);
    MlpActivations critic;
    model.CriticForward(theta, critic_obs(Eigen::all, cols), &critic);
    const Eigen::MatrixXf error = critic.output() - returns(cols).transpose();
    (*losses)(0) += error.cast<double>().squaredNorm();
    model.CriticBackward(theta, critic, (2.0f * inv_batch) * error, gradient);
  };
  ChunkSums sums = SumOverChunks(static_cast<int>(idx.size()), model.num_parameters(), 1, config.num_threads, chunk);
  RegressionLoss out;
  out.total = sums.losses(0) / static_cast<double>(idx.size());
  out.gradient = std::move(sums.gradient);
  return out;
}

RegressionStats DistillationUpdate(const ActorCritic& model, const RegressionConfig& config,
                                   const DistillationData& data, TrainingState* state) {
  LOCO_DEMAND(data.actor_obs.cols() == data.teacher_actions.cols() &&
                  data.actor_obs.cols() == data.true_velocity.cols(),
              "distillation data columns disagree");
  const int n = static_cast<int>(data.actor_obs.cols());
  RegressionStats stats = Regress(model, config, n, 0, model.critic_offset(), state,
                                  [&](const Eigen::VectorXf& theta, const std::vector<int>& c) {
                                    return BehaviourCloningLoss(model, config, theta, data, c);
                                  });
  state->samples += n;
  return stats;
}

RegressionStats CriticFitUpdate(const ActorCritic& model, const RegressionConfig& config, const PpoConfig& returns,
                                const RolloutBuffer& buffer, const Eigen::MatrixXf& last_critic_obs,
                                TrainingState* state) {
  const Ppo ppo(model, returns);
  const Eigen::VectorXf values = ppo.Values(*state, buffer.critic_obs);
  const GaeResult gae = ComputeGae(buffer.rewards, values, buffer.dones, ppo.Values(*state, last_critic_obs),
                                   buffer.num_envs(), returns.gamma, returns.lambda);
  RegressionConfig critic_only = config;
  critic_only.estimator_loss_coef = 0.0;
  return Regress(model, critic_only, buffer.size(), model.critic_offset(), model.num_parameters(), state,
                 [&](const Eigen::VectorXf& theta, const std::vector<int>& c) {
                   return ValueRegressionLoss(model, critic_only, theta, buffer.critic_obs, gae.returns, c);
                 });
}

}  // namespace locobench::train
