// The seed's actor (Table II) as written to ONNX: the graph evaluates to the same numbers as a direct Eigen evaluation
// of the same weights, OpenCV dnn agrees, the shipped file is what the writer makes, and the package binds to Ask1.
#include <gtest/gtest.h>

#include <fstream>
#include <random>

#include "common/error.h"
#include "policies/neural/ask1_actor.h"
#include "policies/neural/neural_policy.h"
#include "policies/neural/onnx_model.h"
#include "policies/neural/opencv_onnx.h"
#include "policies/neural/seed_policy.h"
#include "robots/robot_loader.h"
#include "test_util.h"

namespace locobench::policies::neural {
namespace {

std::vector<Eigen::VectorXf> RandomObservations(int n, int size, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<float> normal(0.0f, 1.0f);
  std::vector<Eigen::VectorXf> out;
  for (int s = 0; s < n; ++s) {
    Eigen::VectorXf x(size);
    for (int k = 0; k < size; ++k) x(k) = normal(rng);
    out.push_back(x);
  }
  return out;
}

TEST(SeedActor, ArchitectureOfTableTwo) {
  const Ask1ActorConfig config = SeedInitConfig();
  EXPECT_EQ(config.history_size(), 150);
  EXPECT_EQ(config.obs_size(), 165);
  const Ask1ActorWeights w = InitAsk1ActorWeights(config, 1);
  ASSERT_EQ(w.encoder.size(), 4u);
  EXPECT_EQ(w.encoder[0].W.rows(), 256);
  EXPECT_EQ(w.encoder[0].W.cols(), 150);
  EXPECT_EQ(w.encoder[2].W.rows(), 64);
  EXPECT_EQ(w.encoder[3].W.rows(), 32);
  EXPECT_EQ(w.estimator[3].W.rows(), 3);
  EXPECT_EQ(w.actor[0].W.cols(), 32 + 3 + 3 + 12);
  EXPECT_EQ(w.actor[3].W.rows(), 12);
}

TEST(SeedActor, InitialisationIsDeterministic) {
  const Ask1ActorConfig config;
  const Ask1ActorWeights a = InitAsk1ActorWeights(config, 7), b = InitAsk1ActorWeights(config, 7);
  const Ask1ActorWeights c = InitAsk1ActorWeights(config, 8);
  EXPECT_EQ(a.actor[1].W, b.actor[1].W);
  EXPECT_NE(a.actor[1].W, c.actor[1].W);
  // torch.nn.Linear's bound 1/√fan_in.
  EXPECT_LE(a.encoder[0].W.cwiseAbs().maxCoeff(), 1.0f / std::sqrt(150.0f));
  EXPECT_GT(a.encoder[0].W.cwiseAbs().maxCoeff(), 0.9f / std::sqrt(150.0f));
}

TEST(SeedActor, OnnxGraphMatchesDirectEvaluation) {
  const Ask1ActorConfig config;
  const Ask1ActorWeights w = InitAsk1ActorWeights(config, 5, /*actor_output_gain=*/1.0f);
  const auto model = OnnxModel::FromBytes(WriteAsk1ActorOnnx(config, w, {}), "ask1_actor");
  OnnxSession session(model);
  const int actions = model->FindOutput("actions");
  const int velocity = model->FindOutput("estimated_base_velocity");
  ASSERT_GE(actions, 0);
  ASSERT_GE(velocity, 0);
  double max_error = 0.0;
  for (const Eigen::VectorXf& x : RandomObservations(100, config.obs_size(), 11)) {
    const Ask1ActorOutput ref = EvaluateAsk1Actor(config, w, x);
    session.SetInput(0, x.data(), x.size());
    session.Run();
    const std::vector<float>& a = session.output(actions).f;
    const std::vector<float>& v = session.output(velocity).f;
    ASSERT_EQ(a.size(), 12u);
    ASSERT_EQ(v.size(), 3u);
    for (int k = 0; k < 12; ++k) max_error = std::max(max_error, double(std::abs(a[k] - ref.actions(k))));
    for (int k = 0; k < 3; ++k) max_error = std::max(max_error, double(std::abs(v[k] - ref.estimated_base_velocity(k))));
  }
  RecordProperty("max_abs_error", std::to_string(max_error * 1e6) + "e-6");
  EXPECT_LT(max_error, 1e-5);
}

TEST(SeedActor, WeightsReadBackFromTheGraphExactly) {
  const Ask1ActorConfig config;
  const Ask1ActorWeights w = InitAsk1ActorWeights(config, 9, /*actor_output_gain=*/1.0f);
  const auto model = OnnxModel::FromBytes(WriteAsk1ActorOnnx(config, w, {}), "ask1_actor");
  const Ask1ActorWeights back = ReadAsk1ActorWeights(config, *model);
  for (const auto& [a, b] : {std::pair{&w.encoder, &back.encoder}, std::pair{&w.estimator, &back.estimator},
                             std::pair{&w.actor, &back.actor}}) {
    ASSERT_EQ(a->size(), b->size());
    for (size_t k = 0; k < a->size(); ++k) {
      EXPECT_EQ((*a)[k].W, (*b)[k].W) << k;
      EXPECT_EQ((*a)[k].b, (*b)[k].b) << k;
    }
  }
  // Another network size: the first layer whose shape differs is named.
  Ask1ActorConfig wider = config;
  wider.actor_hidden = {512, 128, 64};
  try {
    ReadAsk1ActorWeights(wider, *model);
    FAIL() << "a graph of other layer sizes must be refused";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("initializer 'actor.0.weight'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("[512, 50]"), std::string::npos) << e.what();
  }
  // The shipped untrained package reads back as the weights it was made from.
  const auto seed_model = OnnxModel::FromBytes(SeedInitOnnxBytes(), "seed");
  EXPECT_EQ(ReadAsk1ActorWeights(config, *seed_model).actor[3].W,
            InitAsk1ActorWeights(config, kSeedInitWeightsSeed).actor[3].W);
  // A graph that is not the Ask1 actor: the Playground policy's layers have other names.
  const auto playground =
      OnnxModel::Load(std::string(LOCOBENCH_SOURCE_DIR) + "/policies/playground-go1/go1_policy.onnx");
  try {
    ReadAsk1ActorWeights(config, *playground);
    FAIL() << "the Playground graph is not an Ask1 actor";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'encoder.0.weight': missing"), std::string::npos) << e.what();
  }
  EXPECT_EQ(model->FindConstant("no_such_tensor"), nullptr);
  EXPECT_EQ(model->FindConstant("obs"), nullptr);  // an input, computed at run time
}

TEST(SeedActor, ShippedFileIsWhatTheWriterMakes) {
  std::ifstream file(testing::SeedDir() + "/ask1_seed_init.onnx", std::ios::binary);
  ASSERT_TRUE(file.good());
  const std::string shipped((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  EXPECT_TRUE(shipped == SeedInitOnnxBytes())
      << "policies/ask1-seed-init/ask1_seed_init.onnx is stale: rebuild it with locobench_make_seed_policy";
}

TEST(SeedActor, OpenCvDnnAgrees) {
  const std::string path = testing::SeedDir() + "/ask1_seed_init.onnx";
  OnnxSession ours(OnnxModel::Load(path));
  OpenCvOnnxModel theirs(path);
  double max_error = 0.0;
  for (const Eigen::VectorXf& x : RandomObservations(20, 165, 3)) {
    const std::vector<float> input(x.data(), x.data() + x.size());
    const std::vector<float> a = ours.Evaluate(input, ours.model().FindOutput("actions"));
    const std::vector<float> b = theirs.Evaluate(input, "actions");
    ASSERT_EQ(a.size(), b.size());
    for (size_t k = 0; k < a.size(); ++k) max_error = std::max(max_error, double(std::abs(a[k] - b[k])));
  }
  RecordProperty("opencv_max_abs_difference", std::to_string(max_error * 1e6) + "e-6");
  EXPECT_LT(max_error, 1e-5);
}

TEST(SeedActor, PackageDrivesAsk1NearTheDefaultPose) {
  const robots::RobotModel ask1 = robots::LoadRobot("ask1");
  const auto package = LoadPolicyPackage(testing::SeedDir());
  EXPECT_EQ(package->spec.observation_size(), 165);
  NeuralPolicy policy(package, ask1);
  policy.Reset(9);
  Observation obs;
  obs.q = ask1.config().default_q;
  obs.qd = Eigen::VectorXd::Zero(ask1.nq());
  obs.command.vx_mps = 0.5;
  for (int step = 0; step < 10; ++step) {
    const Action a = policy.Act(obs);
    ASSERT_TRUE(a.q_target.allFinite());
    // Untrained, output layer × 0.01: |a| small, targets within 0.25 · 0.1 rad of the default pose.
    EXPECT_LT((a.q_target - ask1.config().default_q).cwiseAbs().maxCoeff(), 0.025);
    EXPECT_DOUBLE_EQ(a.kp(0), 20.0);
    EXPECT_DOUBLE_EQ(a.kd(0), 0.5);
  }
}

}  // namespace
}  // namespace locobench::policies::neural
