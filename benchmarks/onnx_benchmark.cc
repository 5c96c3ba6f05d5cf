// Inference cost per call of every ONNX fixture, with our evaluator and with OpenCV dnn; the floor of one read of each
// model's weights; the full NeuralPolicy::Act (observation assembly + inference + action mapping); and for scale one
// 50 Hz control step of Go1 standing on flat ground (4 PD physics steps of 5 ms). Figures go to docs/policies.md;
// nothing here asserts a time.
#include <benchmark/benchmark.h>

#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "policies/neural/neural_policy.h"
#include "policies/neural/onnx_model.h"
#include "policies/neural/opencv_onnx.h"
#include "policies/neural/simd.h"
#include "robots/robot_loader.h"
#include "sim/world.h"

namespace {

using namespace locobench;
using namespace locobench::policies::neural;

const std::string kSource = LOCOBENCH_SOURCE_DIR;

struct Fixture {
  std::string name, path, output;
};

std::vector<Fixture> Fixtures() {
  const std::string data = kSource + "/tests/policies/data/";
  return {{"rsl_mlp_opset11", data + "rsl_mlp_opset11.onnx", ""},
          {"rsl_mlp_opset17", data + "rsl_mlp_opset17.onnx", ""},
          {"ops_mix_opset13", data + "ops_mix_opset13.onnx", ""},
          {"playground_go1", kSource + "/policies/playground-go1/go1_policy.onnx", ""},
          {"ask1_seed_init", kSource + "/policies/ask1-seed-init/ask1_seed_init.onnx", "actions"}};
}

// A fixed, non-trivial input (zeros would let ELU/Tanh take their cheap branches everywhere).
std::vector<float> Input(std::int64_t size) {
  std::vector<float> x(static_cast<size_t>(size));
  for (size_t k = 0; k < x.size(); ++k) x[k] = 0.37f * static_cast<float>((k * 7919) % 13) - 2.0f;
  return x;
}

void BM_Ours(benchmark::State& state, const Fixture& fixture) {
  OnnxSession session(OnnxModel::Load(fixture.path));
  const std::vector<float> x = Input(session.model().inputs()[0].numel());
  const int output = fixture.output.empty() ? 0 : session.model().FindOutput(fixture.output);
  for (auto _ : state) {
    const std::vector<float>& y = session.Evaluate(x, output);
    benchmark::DoNotOptimize(y.data());
  }
  state.counters["parameters"] = static_cast<double>(session.model().num_parameters());
}

// The floor under any float32 evaluation at batch 1: one read of as many floats as the model has parameters, summed
// into eight independent vector chains, nothing else; same vector width and CPU clones as the product kernel
// (packed_matrix.cc), and cache-resident across iterations as the weights are in BM_Ours.
LOCOBENCH_CPU_CLONES
float SumAll(const float* p, std::int64_t n) {
  Vec8 acc[8] = {};
  for (std::int64_t k = 0; k + 64 <= n; k += 64) {
    for (int v = 0; v < 8; ++v) {
      Vec8 w;
      std::memcpy(&w, p + k + 8 * v, sizeof(w));
      acc[v] += w;
    }
  }
  for (int v = 1; v < 8; ++v) acc[0] += acc[v];
  return acc[0][0];
}

void BM_WeightReadFloor(benchmark::State& state, const Fixture& fixture) {
  const std::int64_t n = OnnxModel::Load(fixture.path)->num_parameters();
  const std::vector<float> weights(static_cast<size_t>(n), 1e-3f);
  for (auto _ : state) benchmark::DoNotOptimize(SumAll(weights.data(), n));
  state.SetBytesProcessed(state.iterations() * n * static_cast<std::int64_t>(sizeof(float)));
}

void BM_OpenCv(benchmark::State& state, const Fixture& fixture) {
  std::unique_ptr<OpenCvOnnxModel> model;
  try {
    model = std::make_unique<OpenCvOnnxModel>(fixture.path);
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
    return;
  }
  const std::vector<float> x = Input(OnnxModel::Load(fixture.path)->inputs()[0].numel());
  for (auto _ : state) {
    std::vector<float> y = model->Evaluate(x, fixture.output);
    benchmark::DoNotOptimize(y.data());
  }
}

void BM_NeuralPolicyAct(benchmark::State& state, const std::string& package, const std::string& robot_name) {
  const robots::RobotModel robot = robots::LoadRobot(robot_name);
  NeuralPolicy policy(LoadPolicyPackage(kSource + "/policies/" + package), robot, {.observation_noise = true});
  policy.Reset(1);
  policies::Observation obs;
  obs.q = robot.config().default_q;
  obs.qd = Eigen::VectorXd::Constant(robot.nq(), 0.1);
  obs.command.vx_mps = 0.5;
  for (auto _ : state) {
    policies::Action a = policy.Act(obs);
    benchmark::DoNotOptimize(a.q_target.data());
  }
}

// One control step at 50 Hz: 4 physics steps of 5 ms with PD at the default pose (Go1 standing, flat ground).
void BM_Go1ControlStep(benchmark::State& state) {
  const robots::RobotModel robot = robots::LoadRobot("go1");
  sim::World world(robot, nullptr, sim::WorldConfig{});
  sim::InitialState initial;
  initial.p_WB = Eigen::Vector3d(0.0, 0.0, robot.config().nominal_base_height_m);
  world.Reset(initial);
  const Eigen::VectorXd tau_ff = Eigen::VectorXd::Zero(robot.nq());
  // Settle first so the timed steps are steady standing, not the drop.
  for (int k = 0; k < 200; ++k) world.StepPd(robot.config().default_q, robot.config().kp, robot.config().kd, tau_ff);
  for (auto _ : state) {
    for (int k = 0; k < 4; ++k) world.StepPd(robot.config().default_q, robot.config().kp, robot.config().kd, tau_ff);
    benchmark::DoNotOptimize(world.state().q.data());
  }
}

}  // namespace

int main(int argc, char** argv) {
  for (const Fixture& f : Fixtures()) {
    benchmark::RegisterBenchmark(("ours/" + f.name).c_str(), BM_Ours, f)->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark(("opencv_dnn/" + f.name).c_str(), BM_OpenCv, f)->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark(("weight_read_floor/" + f.name).c_str(), BM_WeightReadFloor, f)
        ->Unit(benchmark::kMicrosecond);
  }
  benchmark::RegisterBenchmark("neural_policy_act/playground-go1", BM_NeuralPolicyAct, std::string("playground-go1"),
                               std::string("go1"))
      ->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("neural_policy_act/ask1-seed-init", BM_NeuralPolicyAct, std::string("ask1-seed-init"),
                               std::string("ask1"))
      ->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("go1_control_step_flat", BM_Go1ControlStep)->Unit(benchmark::kMicrosecond);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
