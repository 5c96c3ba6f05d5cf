#include "train/mlp.h"

#include <cmath>

#include "common/error.h"

#include <cblas.h>

#include <mutex>

namespace locobench::train {

namespace {

// The trainer parallelises over minibatch chunks itself (minibatch.h); OpenBLAS threads inside each product would
// oversubscribe the cores. Set once, before the first product.
void UseSingleThreadedBlas() {
  static std::once_flag once;
  std::call_once(once, [] { openblas_set_num_threads(1); });
}

}  // namespace

Mlp::Mlp(int input_size, std::vector<int> hidden, int output_size, OutputActivation output, int offset)
    : output_(output), offset_(offset) {
  UseSingleThreadedBlas();
  LOCO_DEMAND(input_size > 0 && output_size > 0, "an MLP needs inputs and outputs");
  widths_.push_back(input_size);
  for (int w : hidden) {
    LOCO_DEMAND(w > 0, "hidden layer widths must be positive");
    widths_.push_back(w);
  }
  widths_.push_back(output_size);
  int at = offset;
  for (int k = 0; k < num_layers(); ++k) {
    layer_offsets_.push_back(at);
    at += layer_output_size(k) * layer_input_size(k) + layer_output_size(k);
  }
  num_parameters_ = at - offset;
}

Eigen::Map<const RowMajorMatrixXf> Mlp::W(const Eigen::VectorXf& theta, int k) const {
  return {theta.data() + layer_offsets_[static_cast<size_t>(k)], layer_output_size(k), layer_input_size(k)};
}
Eigen::Map<RowMajorMatrixXf> Mlp::W(Eigen::VectorXf* theta, int k) const {
  return {theta->data() + layer_offsets_[static_cast<size_t>(k)], layer_output_size(k), layer_input_size(k)};
}
Eigen::Map<const Eigen::VectorXf> Mlp::b(const Eigen::VectorXf& theta, int k) const {
  return {theta.data() + layer_offsets_[static_cast<size_t>(k)] + layer_output_size(k) * layer_input_size(k),
          layer_output_size(k)};
}
Eigen::Map<Eigen::VectorXf> Mlp::b(Eigen::VectorXf* theta, int k) const {
  return {theta->data() + layer_offsets_[static_cast<size_t>(k)] + layer_output_size(k) * layer_input_size(k),
          layer_output_size(k)};
}

void Mlp::Initialize(Eigen::VectorXf* theta, Rng* rng, float output_gain) const {
  LOCO_DEMAND(theta->size() >= end(), "parameter vector too short for the MLP");
  for (int k = 0; k < num_layers(); ++k) {
    const float bound = 1.0f / std::sqrt(static_cast<float>(layer_input_size(k)));
    const float gain = k + 1 == num_layers() ? output_gain : 1.0f;
    auto w = W(theta, k);
    for (int r = 0; r < w.rows(); ++r) {
      for (int c = 0; c < w.cols(); ++c) w(r, c) = gain * bound * static_cast<float>(rng->Uniform(-1.0, 1.0));
    }
    auto bias = b(theta, k);
    for (int r = 0; r < bias.size(); ++r) bias(r) = gain * bound * static_cast<float>(rng->Uniform(-1.0, 1.0));
  }
}

void Mlp::Forward(const Eigen::VectorXf& theta, const Eigen::Ref<const Eigen::MatrixXf>& x,
                  MlpActivations* activations) const {
  LOCO_DEMAND(x.rows() == input_size(), "MLP input has the wrong number of rows");
  activations->layer.resize(static_cast<size_t>(num_layers()) + 1);
  activations->layer[0] = x;
  for (int k = 0; k < num_layers(); ++k) {
    Eigen::MatrixXf& y = activations->layer[static_cast<size_t>(k) + 1];
    const Eigen::MatrixXf& in = activations->layer[static_cast<size_t>(k)];
    y.resize(layer_output_size(k), in.cols());
    // y = W x: W row-major (out × in) is the column-major (in × out) matrix W^T.
    cblas_sgemm(CblasColMajor, CblasTrans, CblasNoTrans, layer_output_size(k), static_cast<int>(in.cols()),
                layer_input_size(k), 1.0f, W(theta, k).data(), layer_input_size(k), in.data(), layer_input_size(k),
                0.0f, y.data(), layer_output_size(k));
    y.colwise() += b(theta, k);
    if (k + 1 < num_layers()) {
      // ELU branch-free as max(z, 0) + exp(min(z, 0)) − 1, so that Eigen vectorises the exp; exp − 1 instead of
      // expm1 costs < 1e-7 absolute, which is what matters here.
      y = y.array().max(0.0f) + (y.array().min(0.0f).exp() - 1.0f);
    } else if (output_ == OutputActivation::kTanh) {
      y = y.array().tanh();
    }
  }
}

void Mlp::Backward(const Eigen::VectorXf& theta, const MlpActivations& activations, const Eigen::MatrixXf& dy,
                   Eigen::VectorXf* gradient, Eigen::MatrixXf* dx) const {
  LOCO_DEMAND(static_cast<int>(activations.layer.size()) == num_layers() + 1, "activations of another MLP");
  LOCO_DEMAND(dy.rows() == output_size() && dy.cols() == activations.output().cols(), "dL/dy has the wrong shape");
  // dz: dL/d(pre-activation) of the current layer.
  Eigen::MatrixXf dz = dy;
  if (output_ == OutputActivation::kTanh) dz.array() *= 1.0f - activations.output().array().square();
  for (int k = num_layers() - 1; k >= 0; --k) {
    const Eigen::MatrixXf& input = activations.layer[static_cast<size_t>(k)];
    // dW += dz x^T, written as its column-major transpose: dW^T += x dz^T.
    cblas_sgemm(CblasColMajor, CblasNoTrans, CblasTrans, layer_input_size(k), layer_output_size(k),
                static_cast<int>(input.cols()), 1.0f, input.data(), layer_input_size(k), dz.data(),
                layer_output_size(k), 1.0f, W(gradient, k).data(), layer_input_size(k));
    b(gradient, k) += dz.rowwise().sum();
    if (k == 0 && dx == nullptr) break;
    // dx = W^T dz.
    Eigen::MatrixXf d_input(layer_input_size(k), dz.cols());
    cblas_sgemm(CblasColMajor, CblasNoTrans, CblasNoTrans, layer_input_size(k), static_cast<int>(dz.cols()),
                layer_output_size(k), 1.0f, W(theta, k).data(), layer_input_size(k), dz.data(), layer_output_size(k),
                0.0f, d_input.data(), layer_input_size(k));
    if (k == 0) {
      *dx = std::move(d_input);
      break;
    }
    // The input of layer k is the ELU output of layer k − 1.
    dz = d_input.binaryExpr(input, [](float g, float a) { return a < 0.0f ? g * (a + 1.0f) : g; });
  }
}

}  // namespace locobench::train
