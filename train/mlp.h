// A multilayer perceptron for training: batched forward, backward and torch.nn.Linear's initialisation, on parameters
// the caller owns (one flat float32 vector for a whole model, so the optimiser and checkpoints see one array).
//
// Model/Data split: Mlp is only the shape and where its parameters sit in the flat vector; the values live in the
// caller's vector and the per-call activations in an MlpActivations. Batches are matrices with one sample per column.
//
// Parameter layout of layer k, from offset(): W_k (out × in, row-major, the layout of torch.nn.Linear.weight and of
// the ONNX Gemm with transB = 1 that policies/neural/ask1_actor writes), then b_k (out).
//
// The three products per layer go to OpenBLAS's sgemm (single-threaded; it picks AVX2/AVX-512 kernels at run time,
// where Eigen in a build without -march has SSE2 only): 1.8× faster updates, docs/training.md "Learning code".
#pragma once

#include <Eigen/Core>
#include <vector>

#include "common/random.h"

namespace locobench::train {

enum class OutputActivation { kLinear, kTanh };

using RowMajorMatrixXf = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// Activations of one forward pass: layer[0] is the input, layer[k] the output of layer k (after ELU or the output
// activation). Backward needs nothing else: ELU'(z) = a + 1 for z < 0 (a < 0), tanh'(z) = 1 − a².
struct MlpActivations {
  std::vector<Eigen::MatrixXf> layer;
  const Eigen::MatrixXf& output() const { return layer.back(); }
};

class Mlp {
 public:
  Mlp() = default;
  // Hidden layers use ELU (α = 1). Parameters start at `offset` in the flat vector.
  Mlp(int input_size, std::vector<int> hidden, int output_size, OutputActivation output, int offset);

  int input_size() const { return widths_.front(); }
  int output_size() const { return widths_.back(); }
  int num_layers() const { return static_cast<int>(widths_.size()) - 1; }
  int layer_input_size(int k) const { return widths_[static_cast<size_t>(k)]; }
  int layer_output_size(int k) const { return widths_[static_cast<size_t>(k) + 1]; }
  int offset() const { return offset_; }
  int num_parameters() const { return num_parameters_; }
  int end() const { return offset_ + num_parameters_; }
  OutputActivation output_activation() const { return output_; }

  // Views of layer k's weights (out × in, row-major) and bias inside a flat parameter (or gradient) vector.
  Eigen::Map<const RowMajorMatrixXf> W(const Eigen::VectorXf& theta, int k) const;
  Eigen::Map<RowMajorMatrixXf> W(Eigen::VectorXf* theta, int k) const;
  Eigen::Map<const Eigen::VectorXf> b(const Eigen::VectorXf& theta, int k) const;
  Eigen::Map<Eigen::VectorXf> b(Eigen::VectorXf* theta, int k) const;

  // torch.nn.Linear's default: weights and biases U(±1/√fan_in); `output_gain` scales the output layer.
  void Initialize(Eigen::VectorXf* theta, Rng* rng, float output_gain = 1.0f) const;

  // x (input × B) → activations->output() (output × B).
  void Forward(const Eigen::VectorXf& theta, const Eigen::Ref<const Eigen::MatrixXf>& x,
               MlpActivations* activations) const;
  // Given dL/dy (output × B) for the activations of one Forward, adds dL/dθ into *gradient (same layout as theta)
  // and, when dx is not null, writes dL/dx (input × B).
  void Backward(const Eigen::VectorXf& theta, const MlpActivations& activations, const Eigen::MatrixXf& dy,
                Eigen::VectorXf* gradient, Eigen::MatrixXf* dx) const;

 private:
  std::vector<int> widths_;
  std::vector<int> layer_offsets_;
  OutputActivation output_ = OutputActivation::kLinear;
  int offset_ = 0;
  int num_parameters_ = 0;
};

}  // namespace locobench::train
