#include "policies/neural/ask1_actor.h"

#include <cmath>

#include "common/error.h"
#include "common/random.h"
#include "policies/neural/onnx_model.h"
#include "policies/neural/onnx_writer.h"

namespace locobench::policies::neural {
namespace {

std::vector<LinearLayer> InitMlp(int in, const std::vector<int>& hidden, int out, Rng* rng) {
  std::vector<LinearLayer> layers;
  std::vector<int> widths = hidden;
  widths.push_back(out);
  int fan_in = in;
  for (int width : widths) {
    const float bound = 1.0f / std::sqrt(static_cast<float>(fan_in));
    LinearLayer layer{Eigen::MatrixXf(width, fan_in), Eigen::VectorXf(width)};
    for (int r = 0; r < width; ++r) {
      for (int c = 0; c < fan_in; ++c) layer.W(r, c) = bound * static_cast<float>(rng->Uniform(-1.0, 1.0));
    }
    for (int r = 0; r < width; ++r) layer.b(r) = bound * static_cast<float>(rng->Uniform(-1.0, 1.0));
    layers.push_back(std::move(layer));
    fan_in = width;
  }
  return layers;
}

Eigen::VectorXf Elu(const Eigen::VectorXf& x) {
  return x.unaryExpr([](float v) { return v < 0.0f ? std::expm1(v) : v; });
}

Eigen::VectorXf RunMlp(const std::vector<LinearLayer>& layers, Eigen::VectorXf x) {
  for (size_t k = 0; k < layers.size(); ++k) {
    x = layers[k].W * x + layers[k].b;
    if (k + 1 < layers.size()) x = Elu(x);
  }
  return x;
}

// Appends Gemm(+Elu) nodes for one MLP to the builder; returns the output value's name.
std::string AddMlp(OnnxGraphBuilder* g, const std::string& prefix, const std::vector<LinearLayer>& layers,
                   std::string x) {
  for (size_t k = 0; k < layers.size(); ++k) {
    const LinearLayer& layer = layers[k];
    const std::string name = prefix + "." + std::to_string(k);
    std::vector<float> w(static_cast<size_t>(layer.W.size()));
    // Row-major (out × in), the layout of torch.nn.Linear.weight.
    for (int r = 0; r < layer.W.rows(); ++r) {
      for (int c = 0; c < layer.W.cols(); ++c) w[static_cast<size_t>(r * layer.W.cols() + c)] = layer.W(r, c);
    }
    const std::string w_name = g->AddInitializer(name + ".weight", {layer.W.rows(), layer.W.cols()}, w);
    const std::string b_name = g->AddInitializer(name + ".bias", {layer.b.size()},
                                                 std::vector<float>(layer.b.data(), layer.b.data() + layer.b.size()));
    x = g->AddNode("Gemm", name + "/Gemm", {x, w_name, b_name}, 1, {{"transB", std::int64_t{1}}})[0];
    if (k + 1 < layers.size()) x = g->AddNode("Elu", name + "/Elu", {x}, 1, {{"alpha", 1.0f}})[0];
  }
  return x;
}

// Reads the layers `prefix`.0 … of widths hidden + [out] on `in` inputs.
std::vector<LinearLayer> ReadMlp(const OnnxModel& model, const std::string& prefix, int in,
                                 const std::vector<int>& hidden, int out) {
  std::vector<int> widths = hidden;
  widths.push_back(out);
  std::vector<LinearLayer> layers;
  int fan_in = in;
  for (size_t k = 0; k < widths.size(); ++k) {
    const std::string name = prefix + "." + std::to_string(k);
    auto read = [&](const std::string& field, std::vector<std::int64_t> shape) -> const std::vector<float>& {
      const Tensor* t = model.FindConstant(name + field);
      if (t == nullptr || t->type != Tensor::Type::kFloat || t->shape != shape) {
        std::string want;
        for (std::int64_t d : shape) want += (want.empty() ? "" : ", ") + std::to_string(d);
        throw InputError(model.source(), "initializer '" + name + field + "'",
                         t == nullptr ? "missing: not a graph of the Ask1 actor (policies/neural/ask1_actor.h)"
                                      : "is not float32 of shape [" + want + "] (another network size)");
      }
      return t->f;
    };
    const int width = widths[k];
    const std::vector<float>& w = read(".weight", {width, fan_in});
    const std::vector<float>& b = read(".bias", {width});
    LinearLayer layer{Eigen::MatrixXf(width, fan_in), Eigen::VectorXf(width)};
    for (int r = 0; r < width; ++r) {
      for (int c = 0; c < fan_in; ++c) layer.W(r, c) = w[static_cast<size_t>(r * fan_in + c)];
      layer.b(r) = b[static_cast<size_t>(r)];
    }
    layers.push_back(std::move(layer));
    fan_in = width;
  }
  return layers;
}

}  // namespace

Ask1ActorWeights ReadAsk1ActorWeights(const Ask1ActorConfig& config, const OnnxModel& model) {
  Ask1ActorWeights w;
  w.encoder = ReadMlp(model, "encoder", config.history_size(), config.encoder_hidden, config.latent_size);
  w.estimator = ReadMlp(model, "estimator", config.history_size(), config.estimator_hidden, config.velocity_size);
  w.actor = ReadMlp(model, "actor", config.actor_input_size(), config.actor_hidden, config.action_size);
  return w;
}

Ask1ActorWeights InitAsk1ActorWeights(const Ask1ActorConfig& config, std::uint64_t seed, float actor_output_gain) {
  Rng rng(seed);
  Ask1ActorWeights w;
  w.encoder = InitMlp(config.history_size(), config.encoder_hidden, config.latent_size, &rng);
  w.estimator = InitMlp(config.history_size(), config.estimator_hidden, config.velocity_size, &rng);
  w.actor = InitMlp(config.actor_input_size(), config.actor_hidden, config.action_size, &rng);
  w.actor.back().W *= actor_output_gain;
  w.actor.back().b *= actor_output_gain;
  return w;
}

std::string WriteAsk1ActorOnnx(const Ask1ActorConfig& config, const Ask1ActorWeights& weights,
                               const std::vector<std::pair<std::string, std::string>>& metadata, int opset) {
  LOCO_DEMAND(opset >= 10, "the actor graph uses Slice with tensor inputs (opset >= 10)");
  OnnxGraphBuilder g("ask1_actor", opset);
  g.SetDocString("Seed actor (Ask1 paper, Table II): history encoder, state estimator, actor MLP with tanh output.");
  for (const auto& [key, value] : metadata) g.AddMetadata(key, value);
  const std::int64_t n_obs = config.obs_size();
  g.AddInput("obs", {1, n_obs});
  // obs → history, [command, gait]: two Slices rather than one Split, because OpenCV dnn 4.6 cannot import a Split
  // whose sizes are an input (opset ≥ 13), and the graph should load in other evaluators too.
  const std::int64_t n_hist = config.history_size();
  const std::string axis = g.AddInitializerInt64("slice_axis", {1}, {1});
  const std::string s0 = g.AddInitializerInt64("history_start", {1}, {0});
  const std::string s1 = g.AddInitializerInt64("history_end", {1}, {n_hist});
  const std::string s2 = g.AddInitializerInt64("rest_end", {1}, {n_obs});
  const std::vector<std::string> parts = {
      g.AddNode("Slice", "history", {"obs", s0, s1, axis}, 1, {}, {"history"})[0],
      g.AddNode("Slice", "command_and_gait", {"obs", s1, s2, axis}, 1, {}, {"command_and_gait"})[0]};
  const std::string h = AddMlp(&g, "encoder", weights.encoder, parts[0]);
  const std::string v = AddMlp(&g, "estimator", weights.estimator, parts[0]);
  g.AddNode("Identity", "estimated_base_velocity", {v}, 1, {}, {"estimated_base_velocity"});
  const std::string x = g.AddNode("Concat", "actor_input", {h, v, parts[1]}, 1, {{"axis", std::int64_t{1}}})[0];
  const std::string y = AddMlp(&g, "actor", weights.actor, x);
  g.AddNode("Tanh", "actions", {y}, 1, {}, {"actions"});
  g.AddOutput("actions", {1, config.action_size});
  g.AddOutput("estimated_base_velocity", {1, config.velocity_size});
  return g.Serialize();
}

Ask1ActorOutput EvaluateAsk1Actor(const Ask1ActorConfig& config, const Ask1ActorWeights& weights,
                                  const Eigen::VectorXf& obs) {
  LOCO_DEMAND(obs.size() == config.obs_size(), "observation size differs from the actor's");
  const Eigen::VectorXf history = obs.head(config.history_size());
  Ask1ActorOutput out;
  out.latent = RunMlp(weights.encoder, history);
  out.estimated_base_velocity = RunMlp(weights.estimator, history);
  Eigen::VectorXf x(config.actor_input_size());
  x << out.latent, out.estimated_base_velocity, obs.tail(obs.size() - config.history_size());
  out.actions = RunMlp(weights.actor, x).array().tanh();
  return out;
}

}  // namespace locobench::policies::neural
