#include "train/mlp.h"

#include <cmath>

#include "common/error.h"

#ifdef LOCOBENCH_TRAIN_OPENBLAS
#include <cblas.h>
#endif

namespace locobench::train {

Mlp::Mlp(int input_size, std::vector<int> hidden, int output_size, OutputActivation output, int offset)
    : output_(output), offset_(offset) {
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

void Mlp::Initialize(Eigen::VectorXf* theta, terrains::Rng* rng, float output_gain) const {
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
#ifdef LOCOBENCH_TRAIN_OPENBLAS
    const Eigen::MatrixXf& in = activations->layer[static_cast<size_t>(k)];
    y.resize(layer_output_size(k), in.cols());
    cblas_sgemm(CblasColMajor, CblasTrans, CblasNoTrans, layer_output_size(k), in.cols(), layer_input_size(k), 1.0f,
                W(theta, k).data(), layer_input_size(k), in.data(), layer_input_size(k), 0.0f, y.data(),
                layer_output_size(k));
#else
    y.noalias() = W(theta, k) * activations->layer[static_cast<size_t>(k)];
#endif
    y.colwise() += b(theta, k);
    if (k + 1 < num_layers()) {
      y = y.unaryExpr([](float z) { return z < 0.0f ? std::expm1(z) : z; });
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
#ifdef LOCOBENCH_TRAIN_OPENBLAS
    cblas_sgemm(CblasColMajor, CblasNoTrans, CblasTrans, layer_input_size(k), layer_output_size(k), input.cols(), 1.0f,
                input.data(), layer_input_size(k), dz.data(), layer_output_size(k), 1.0f, W(gradient, k).data(),
                layer_input_size(k));
#else
    W(gradient, k).noalias() += dz * input.transpose();
#endif
    b(gradient, k) += dz.rowwise().sum();
    if (k == 0 && dx == nullptr) break;
#ifdef LOCOBENCH_TRAIN_OPENBLAS
    Eigen::MatrixXf d_input(layer_input_size(k), dz.cols());
    cblas_sgemm(CblasColMajor, CblasNoTrans, CblasNoTrans, layer_input_size(k), dz.cols(), layer_output_size(k), 1.0f,
                W(theta, k).data(), layer_input_size(k), dz.data(), layer_output_size(k), 0.0f, d_input.data(),
                layer_input_size(k));
#else
    Eigen::MatrixXf d_input = W(theta, k).transpose() * dz;
#endif
    if (k == 0) {
      *dx = std::move(d_input);
      break;
    }
    // The input of layer k is the ELU output of layer k − 1.
    dz = d_input.binaryExpr(input, [](float g, float a) { return a < 0.0f ? g * (a + 1.0f) : g; });
  }
}

}  // namespace locobench::train
