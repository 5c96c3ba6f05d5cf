#include "train/actor_critic.h"

#include <cmath>

#include "common/error.h"

namespace locobench::train {
namespace {

std::vector<policies::neural::LinearLayer> ExportMlp(const Mlp& mlp, const Eigen::VectorXf& theta) {
  std::vector<policies::neural::LinearLayer> layers;
  for (int k = 0; k < mlp.num_layers(); ++k) layers.push_back({mlp.W(theta, k), mlp.b(theta, k)});
  return layers;
}

void ImportMlp(const Mlp& mlp, const std::vector<policies::neural::LinearLayer>& layers, Eigen::VectorXf* theta,
               const char* what) {
  LOCO_DEMAND(static_cast<int>(layers.size()) == mlp.num_layers(), std::string(what) + ": layer count differs");
  for (int k = 0; k < mlp.num_layers(); ++k) {
    const auto& layer = layers[static_cast<size_t>(k)];
    LOCO_DEMAND(layer.W.rows() == mlp.layer_output_size(k) && layer.W.cols() == mlp.layer_input_size(k) &&
                    layer.b.size() == mlp.layer_output_size(k),
                std::string(what) + ": layer shape differs");
    mlp.W(theta, k) = layer.W;
    mlp.b(theta, k) = layer.b;
  }
}

}  // namespace

ActorCritic::ActorCritic(const ActorCriticConfig& config) : config_(config) {
  const auto& a = config.actor;
  const int history = a.history_size();
  encoder_ = Mlp(history, a.encoder_hidden, a.latent_size, OutputActivation::kLinear, 0);
  estimator_ = Mlp(history, a.estimator_hidden, a.velocity_size, OutputActivation::kLinear, encoder_.end());
  actor_ = Mlp(a.actor_input_size(), a.actor_hidden, a.action_size, OutputActivation::kTanh, estimator_.end());
  log_std_offset_ = actor_.end();
  critic_ = Mlp(config.critic_input_size, config.critic_hidden, 1, OutputActivation::kLinear,
                log_std_offset_ + a.action_size);
  LOCO_DEMAND(config.initial_std > 0.0, "initial_std must be positive");
}

Eigen::VectorXf ActorCritic::Initialize(Rng* rng) const {
  Eigen::VectorXf theta = Eigen::VectorXf::Zero(num_parameters());
  encoder_.Initialize(&theta, rng);
  estimator_.Initialize(&theta, rng);
  actor_.Initialize(&theta, rng, config_.actor_output_gain);
  theta.segment(log_std_offset_, action_size()).setConstant(static_cast<float>(std::log(config_.initial_std)));
  critic_.Initialize(&theta, rng);
  return theta;
}

Eigen::Map<const Eigen::VectorXf> ActorCritic::log_std(const Eigen::VectorXf& theta) const {
  return {theta.data() + log_std_offset_, action_size()};
}

void ActorCritic::ActorForward(const Eigen::VectorXf& theta, const Eigen::Ref<const Eigen::MatrixXf>& obs,
                               ActorPass* pass) const {
  LOCO_DEMAND(obs.rows() == actor_input_size(), "actor input has the wrong number of rows");
  const int history = config_.actor.history_size();
  const auto h = obs.topRows(history);
  encoder_.Forward(theta, h, &pass->encoder);
  estimator_.Forward(theta, h, &pass->estimator);
  const int latent = config_.actor.latent_size, velocity = velocity_size();
  const int rest = actor_input_size() - history;
  Eigen::MatrixXf x(latent + velocity + rest, obs.cols());
  x.topRows(latent) = pass->encoder.output();
  x.middleRows(latent, velocity) = pass->estimator.output();
  x.bottomRows(rest) = obs.bottomRows(rest);
  actor_.Forward(theta, x, &pass->actor);
}

void ActorCritic::ActorBackward(const Eigen::VectorXf& theta, const ActorPass& pass, const Eigen::MatrixXf& d_mean,
                                const Eigen::MatrixXf& d_velocity, Eigen::VectorXf* gradient) const {
  Eigen::MatrixXf dx;
  actor_.Backward(theta, pass.actor, d_mean, gradient, &dx);
  // Only the latent rows flow back: v̂ is a stopped-gradient input and command/gait are data.
  encoder_.Backward(theta, pass.encoder, dx.topRows(config_.actor.latent_size), gradient, nullptr);
  if (d_velocity.size() > 0) estimator_.Backward(theta, pass.estimator, d_velocity, gradient, nullptr);
}

void ActorCritic::CriticForward(const Eigen::VectorXf& theta, const Eigen::Ref<const Eigen::MatrixXf>& critic_obs,
                                MlpActivations* activations) const {
  critic_.Forward(theta, critic_obs, activations);
}

void ActorCritic::CriticBackward(const Eigen::VectorXf& theta, const MlpActivations& activations,
                                 const Eigen::MatrixXf& d_value, Eigen::VectorXf* gradient) const {
  critic_.Backward(theta, activations, d_value, gradient, nullptr);
}

policies::neural::Ask1ActorWeights ActorCritic::ToAsk1ActorWeights(const Eigen::VectorXf& theta) const {
  LOCO_DEMAND(theta.size() == num_parameters(), "parameter vector of another model");
  return {ExportMlp(encoder_, theta), ExportMlp(estimator_, theta), ExportMlp(actor_, theta)};
}

void ActorCritic::SetFromAsk1ActorWeights(const policies::neural::Ask1ActorWeights& weights,
                                          Eigen::VectorXf* theta) const {
  LOCO_DEMAND(theta->size() == num_parameters(), "parameter vector of another model");
  ImportMlp(encoder_, weights.encoder, theta, "encoder");
  ImportMlp(estimator_, weights.estimator, theta, "estimator");
  ImportMlp(actor_, weights.actor, theta, "actor");
}

}  // namespace locobench::train
