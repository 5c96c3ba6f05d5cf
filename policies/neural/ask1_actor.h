// The seed paper's actor (Table II, Section III-B) as one ONNX graph.
//
//   obs = [ history (history_frames × proprio, term-major: each term's frames oldest → newest),
//           command (3), gait (num_gait) ]
//   h  = encoder(history)    MLP [256, 128, 64] ELU → latent (32), linear output
//   v̂  = estimator(history)  MLP [256, 128, 64] ELU → 3 (base linear velocity), linear output
//   a  = tanh(actor([h, v̂, command, gait]))   MLP [256, 128, 64] ELU → 12
//
// Graph: input "obs" [1, N]; outputs "actions" [1, 12] and "estimated_base_velocity" [1, 3] (the estimator is trained
// by supervision on the true velocity, so the trainer reads it). Linear layers are Gemm with transB = 1, weights stored
// (out × in) like torch.nn.Linear, so trained torch or C++ weights export without transposing.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

namespace locobench::policies::neural {

class OnnxModel;

struct Ask1ActorConfig {
  int proprio_size = 30;   // projected gravity 3 + base angular velocity 3 + joint positions 12 + joint velocities 12
  int history_frames = 5;  // o_{i-4} … o_i
  int command_size = 3;    // vx, vy, yaw rate
  int gait_size = 12;      // gait clock (sin × 4, cos × 4) + frequency, stance ratio, body height, swing height
  int latent_size = 32;    // h_t
  int velocity_size = 3;   // v̂_t
  int action_size = 12;
  std::vector<int> encoder_hidden{256, 128, 64};
  std::vector<int> estimator_hidden{256, 128, 64};
  std::vector<int> actor_hidden{256, 128, 64};

  int history_size() const { return proprio_size * history_frames; }
  int obs_size() const { return history_size() + command_size + gait_size; }
  int actor_input_size() const { return latent_size + velocity_size + command_size + gait_size; }  // [h, v̂, c, g]
};

// One affine layer y = W x + b, W (out × in).
struct LinearLayer {
  Eigen::MatrixXf W;
  Eigen::VectorXf b;
};

struct Ask1ActorWeights {
  std::vector<LinearLayer> encoder, estimator, actor;  // hidden layers then the output layer
};

// torch.nn.Linear's default initialisation, U(±1/√fan_in) for weights and biases, from a fixed-seed mt19937_64 (our own
// uniform mapping, so the weights are the same with every standard library). The actor's output layer is scaled by
// `actor_output_gain` so that an untrained actor stays near the default pose.
Ask1ActorWeights InitAsk1ActorWeights(const Ask1ActorConfig& config, std::uint64_t seed,
                                      float actor_output_gain = 0.01f);

// The graph as ONNX bytes (opset 17), with `metadata` as key/value provenance.
std::string WriteAsk1ActorOnnx(const Ask1ActorConfig& config, const Ask1ActorWeights& weights,
                               const std::vector<std::pair<std::string, std::string>>& metadata, int opset = 17);

// The weights of a graph WriteAsk1ActorOnnx wrote (its initializers 'encoder.K.weight' …), for the layer sizes of
// `config`; a missing initializer or another shape is an InputError naming the model and the initializer.
Ask1ActorWeights ReadAsk1ActorWeights(const Ask1ActorConfig& config, const OnnxModel& model);

// Direct Eigen evaluation of the same network (float32), independent of ONNX: the tests compare the two.
struct Ask1ActorOutput {
  Eigen::VectorXf actions, estimated_base_velocity, latent;
};
Ask1ActorOutput EvaluateAsk1Actor(const Ask1ActorConfig& config, const Ask1ActorWeights& weights,
                                  const Eigen::VectorXf& obs);

}  // namespace locobench::policies::neural
