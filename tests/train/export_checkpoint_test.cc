// The trained actor exported through the ONNX writer equals the in-memory actor; checkpoints read back bit-exactly
// and reject foreign, truncated and newer files; distillation's label clipping and losses.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <numeric>

#include "common/error.h"
#include "common/input_file.h"
#include "common/output_file.h"
#include "gradient_check.h"
#include "policies/neural/ask1_actor.h"
#include "policies/neural/onnx_model.h"
#include "tests/temp_dir.h"
#include "train/checkpoint.h"
#include "train/distillation.h"

namespace locobench::train {
namespace {

namespace fs = std::filesystem;

fs::path TestDir() {
  return locobench::testing::UniqueTempDir(::testing::UnitTest::GetInstance()->current_test_info()->name());
}

const auto Random = testing::RandomMatrix;

// The Table II layout with one hidden layer of `width` per network: a checkpoint's sections without its size.
ActorCriticConfig SmallNetworks(int width) {
  ActorCriticConfig c;
  c.actor.encoder_hidden = {width};
  c.actor.estimator_hidden = {width};
  c.actor.actor_hidden = {width};
  c.critic_hidden = {width};
  return c;
}

TEST(ExportTest, OnnxGraphOfTheTrainedActorEqualsTheInMemoryActor) {
  const ActorCritic model{ActorCriticConfig{}};  // Table II sizes
  // encoder 81,888 + estimator 80,003 + actor 54,988 + log-std 12 + critic (242 inputs) 288,769.
  EXPECT_EQ(model.num_parameters(), 505660);
  Rng rng(3);
  Eigen::VectorXf theta = model.Initialize(&rng);
  // Move the weights away from the initialisation, as training would.
  theta += Random(static_cast<int>(theta.size()), 1, &rng, 0.02);
  const std::string bytes =
      policies::neural::WriteAsk1ActorOnnx(model.config().actor, model.ToAsk1ActorWeights(theta), {{"k", "v"}});
  const auto onnx = policies::neural::OnnxModel::FromBytes(bytes, "trained actor");
  policies::neural::OnnxSession session(onnx);
  const int actions = onnx->FindOutput("actions"), velocity = onnx->FindOutput("estimated_base_velocity");
  const Eigen::MatrixXf obs = Random(model.actor_input_size(), 8, &rng, 2.0);
  ActorPass pass;
  model.ActorForward(theta, obs, &pass);
  for (int c = 0; c < obs.cols(); ++c) {
    const Eigen::VectorXf x = obs.col(c);
    session.SetInput(0, x.data(), x.size());
    session.Run();
    for (int i = 0; i < model.action_size(); ++i) {
      EXPECT_NEAR(session.output(actions).f[static_cast<size_t>(i)], pass.mean()(i, c), 1e-6) << c << "," << i;
    }
    for (int i = 0; i < model.velocity_size(); ++i) {
      EXPECT_NEAR(session.output(velocity).f[static_cast<size_t>(i)], pass.estimated_velocity()(i, c), 1e-6);
    }
  }
}

TEST(CheckpointTest, ReadsBackBitExactly) {
  const fs::path dir = TestDir();
  const ActorCritic model(SmallNetworks(16));
  Checkpoint c{MakeTrainingState(model, 5, 3e-4), {Rng(1), Rng(2)}, std::string("\0curr\xff", 6)};
  Rng noise(9);
  c.state.adam.m = Random(static_cast<int>(c.state.theta.size()), 1, &noise, 1e-3);
  c.state.adam.v = Random(static_cast<int>(c.state.theta.size()), 1, &noise, 1e-6).cwiseAbs();
  c.state.adam.steps = 123;
  c.state.adam.segment_begin = {0, 40};
  c.state.adam.segment_steps = {100, 23};
  c.state.iteration = 7;
  c.state.samples = 7 * 4096;
  c.state.actor_average = Random(model.critic_offset(), 1, &noise, 0.1);
  c.state.rng.Next();
  c.generators[1].Normal();
  const std::string path = (dir / "ckpt.bin").string();
  WriteCheckpoint(path, c);
  EXPECT_FALSE(fs::exists(path + ".tmp-" + std::to_string(::getpid())));
  // float32 throughout: three parameter-sized arrays, the actor's average, three generator states (about 6.5 kB of
  // text each), little else.
  EXPECT_LT(fs::file_size(path),
            4 * static_cast<std::uintmax_t>(3 * c.state.theta.size() + c.state.actor_average.size()) + 24 * 1024);
  const Checkpoint r = ReadCheckpoint(path);
  EXPECT_EQ(r.state.theta, c.state.theta);
  EXPECT_EQ(r.state.adam.m, c.state.adam.m);
  EXPECT_EQ(r.state.adam.v, c.state.adam.v);
  EXPECT_EQ(r.state.adam.steps, 123);
  EXPECT_EQ(r.state.adam.segment_begin, (std::vector<int>{0, 40}));
  EXPECT_EQ(r.state.adam.segment_steps, (std::vector<std::int64_t>{100, 23}));
  EXPECT_EQ(r.state.learning_rate, 3e-4);
  EXPECT_EQ(r.state.iteration, 7);
  EXPECT_EQ(r.state.samples, 7 * 4096);
  EXPECT_EQ(r.state.actor_average, c.state.actor_average);
  EXPECT_EQ(r.caller_state, c.caller_state);
  ASSERT_EQ(r.generators.size(), 2u);
  // The generators continue where they were.
  Rng a = r.state.rng, b = c.state.rng;
  EXPECT_EQ(a.Next(), b.Next());
  Rng g1 = r.generators[1], g2 = c.generators[1];
  EXPECT_EQ(g1.Normal(), g2.Normal());
}

void ExpectReadError(const std::string& path, const std::string& contents, const std::string& message) {
  WriteFileAtomically(path, contents);
  try {
    ReadCheckpoint(path);
    ADD_FAILURE() << "no error for " << message;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
    EXPECT_EQ(e.file(), path);
  }
}

TEST(CheckpointTest, RejectsForeignTruncatedAndNewerFiles) {
  const fs::path dir = TestDir();
  const ActorCritic model(SmallNetworks(4));
  const std::string good_path = (dir / "good.bin").string();
  WriteCheckpoint(good_path, Checkpoint{MakeTrainingState(model, 1, 1e-3), {}, ""});
  const std::string good = ReadInputFile(good_path, "the file");
  const std::string path = (dir / "bad.bin").string();
  ExpectReadError(path, "{\"json\": true}", "not a locobench training checkpoint");
  ExpectReadError(path, good.substr(0, good.size() / 2), "truncated");
  std::string newer = good;
  newer[8] = 5;  // schema version 5
  ExpectReadError(path, newer, "version 5, this build reads 4");
  ExpectReadError(path, good + "x", "data after the last section");
  EXPECT_THROW(ReadCheckpoint((dir / "missing.bin").string()), InputError);
}

// The sections of a current (version 4) file, in order: where each begins, where its data begins and ends (its
// CRC-32 follows).
struct SectionAt {
  std::string name;
  size_t begin = 0, data = 0, end = 0;
};
std::vector<SectionAt> Sections(const std::string& file) {
  std::vector<SectionAt> sections;
  for (size_t at = 12; at < file.size(); at = sections.back().end + 4) {
    std::uint32_t name_size = 0;
    std::memcpy(&name_size, file.data() + at, sizeof(name_size));
    const auto type = static_cast<std::uint8_t>(file[at + 4 + name_size]);
    std::uint64_t count = 0;
    std::memcpy(&count, file.data() + at + 5 + name_size, sizeof(count));
    const size_t data = at + 13 + name_size;
    sections.push_back({file.substr(at + 4, name_size), at, data, data + (type == 1 ? 4 : type == 4 ? 1 : 8) * count});
  }
  return sections;
}
SectionAt FindSection(const std::string& file, const std::string& wanted) {
  for (const SectionAt& section : Sections(file)) {
    if (section.name == wanted) return section;
  }
  ADD_FAILURE() << "no section " << wanted;
  return {};
}

TEST(CheckpointTest, CorruptLengthsAndBitsNameTheSectionBeforeAnyAllocation) {
  const fs::path dir = TestDir();
  const ActorCritic model(SmallNetworks(4));
  const std::string good_path = (dir / "good.bin").string();
  WriteCheckpoint(good_path, Checkpoint{MakeTrainingState(model, 1, 1e-3), {Rng(2)}, "levels"});
  const std::string good = ReadInputFile(good_path, "the file");
  const std::string path = (dir / "bad.bin").string();
  const SectionAt parameters = FindSection(good, "parameters");

  // One flipped bit in the weights: the section's CRC-32 no longer matches.
  std::string flipped = good;
  flipped[parameters.data + 17] ^= 0x04;
  ExpectReadError(path, flipped, "checksum mismatch");
  try {
    ReadCheckpoint(path);
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "parameters");
  }
  // A name length of 0xFFFFFFF0 (4.26 GB allocated before, then exit 2).
  std::string long_name = good;
  const std::uint32_t huge_name = 0xFFFFFFF0u;
  std::memcpy(&long_name[parameters.begin], &huge_name, sizeof(huge_name));
  ExpectReadError(path, long_name, "a section name of 4294967280 bytes");
  // An element count of 2^63 (std::bad_alloc, exit 3, before).
  std::string huge_count = good;
  const std::uint64_t count = std::uint64_t{1} << 63;
  std::memcpy(&huge_count[parameters.data - 8], &count, sizeof(count));
  ExpectReadError(path, huge_count, "9223372036854775808 elements, more than the");
  // A generator count the file cannot hold.
  std::string generators = good;
  const std::int64_t many = std::int64_t{1} << 40;
  std::memcpy(&generators[FindSection(good, "generators").data], &many, sizeof(many));
  ExpectReadError(path, generators, "generators");
}

TEST(CheckpointTest, ReadsTheFuzzSeedsOfEachVersion) {
  // scripts/make_checkpoint_seeds.py writes them from the format's description: the writer and this reader agree.
  for (const char* name : {"small-v3.lbtrain", "small-v4.lbtrain"}) {
    const Checkpoint c = ReadCheckpoint(std::string(LOCOBENCH_SOURCE_DIR) + "/fuzz/corpus/checkpoint/" + name);
    EXPECT_EQ(c.state.theta.size(), 8) << name;
    EXPECT_EQ(c.state.iteration, 3) << name;
    EXPECT_EQ(c.generators.size(), 2u) << name;
    EXPECT_EQ(c.caller_state, "{\"wall_time_s\": 1.5}") << name;
  }
}

// `file` as the given older schema version would have written it: the sections that version lacks removed, and no
// checksums (version 4 added them).
std::string AsOlderVersion(const std::string& file, std::uint32_t version, const std::vector<std::string>& lacks) {
  std::string out = file.substr(0, 8);
  out.append(reinterpret_cast<const char*>(&version), sizeof(version));
  for (const SectionAt& section : Sections(file)) {
    if (std::find(lacks.begin(), lacks.end(), section.name) == lacks.end()) {
      out += file.substr(section.begin, section.end - section.begin);
    }
  }
  return out;
}

TEST(CheckpointTest, ReadsVersionsOneAndTwo) {
  const fs::path dir = TestDir();
  const ActorCritic model(SmallNetworks(8));
  Checkpoint c{MakeTrainingState(model, 2, 1e-3), {Rng(4)}, "levels"};
  c.state.adam.steps = 50;
  c.state.adam.segment_begin = {0, model.critic_offset()};
  c.state.adam.segment_steps = {50, 20};
  Rng noise(3);
  c.state.actor_average = Random(model.critic_offset(), 1, &noise, 0.1);
  const std::string current = (dir / "current.bin").string();
  WriteCheckpoint(current, c);
  const std::string file = ReadInputFile(current, "the file");

  // Version 2 had no actor average: it reads as none.
  const std::string v2 = (dir / "v2.bin").string();
  WriteFileAtomically(v2, AsOlderVersion(file, 2, {"actor_average"}));
  const Checkpoint two = ReadCheckpoint(v2);
  EXPECT_EQ(two.state.theta, c.state.theta);
  EXPECT_EQ(two.state.adam.segment_steps, (std::vector<std::int64_t>{50, 20}));
  EXPECT_EQ(two.state.actor_average.size(), 0);
  EXPECT_EQ(two.caller_state, "levels");

  // Version 1 kept one Adam t for every parameter.
  const std::string v1 = (dir / "v1.bin").string();
  WriteFileAtomically(v1, AsOlderVersion(file, 1, {"adam_segment_begin", "adam_segment_steps", "actor_average"}));
  const Checkpoint one = ReadCheckpoint(v1);
  EXPECT_EQ(one.state.theta, c.state.theta);
  EXPECT_EQ(one.state.adam.m, c.state.adam.m);
  EXPECT_EQ(one.state.adam.segment_begin, (std::vector<int>{0}));
  EXPECT_EQ(one.state.adam.segment_steps, (std::vector<std::int64_t>{50}));
  EXPECT_EQ(one.state.actor_average.size(), 0);
  EXPECT_EQ(one.state.iteration, c.state.iteration);

  // A version-3 reader refuses a file that claims version 2 but holds an average (its sections are out of order).
  WriteFileAtomically(v2, AsOlderVersion(file, 2, {}));
  EXPECT_THROW(ReadCheckpoint(v2), InputError);
}

TEST(CheckpointTest, ReadsVersionTwoWithoutAnActorAverage) {
  // Written by schema version 2 (Adam's t per parameter range, no actor average).
  const Checkpoint c =
      ReadCheckpoint(std::string(LOCOBENCH_SOURCE_DIR) + "/train/runs/ask1-seed-stairs/checkpoint.lbtrain");
  EXPECT_EQ(c.state.iteration, 604);
  EXPECT_GT(c.state.adam.segment_steps.size(), 1u);
  EXPECT_EQ(c.state.actor_average.size(), 0);
  EXPECT_FALSE(c.caller_state.empty());
}

TEST(DistillationTest, LabelsOutsideTheTanhRangeAreClippedAndCounted) {
  Eigen::MatrixXf labels(2, 3);
  labels << 0.5f, 1.5f, -1.0f, -3.0f, 0.99f, 1.0f;
  EXPECT_EQ(ClipToActionRange(&labels), 2);
  EXPECT_EQ(labels(0, 1), 1.0f);
  EXPECT_EQ(labels(1, 0), -1.0f);
  EXPECT_EQ(labels(0, 2), -1.0f);  // on the boundary: not counted
}

ActorCriticConfig SmallNetworks() {
  ActorCriticConfig c;
  c.actor.proprio_size = 3;
  c.actor.history_frames = 2;
  c.actor.command_size = 1;
  c.actor.gait_size = 1;
  c.actor.latent_size = 4;
  c.actor.velocity_size = 2;
  c.actor.action_size = 2;
  c.actor.encoder_hidden = {8};
  c.actor.estimator_hidden = {8};
  c.actor.actor_hidden = {8};
  c.critic_input_size = 5;
  c.critic_hidden = {8};
  return c;
}

TEST(DistillationTest, LossGradientsMatchFiniteDifferences) {
  const ActorCritic model(SmallNetworks());
  Rng rng(12);
  const Eigen::VectorXf theta = model.Initialize(&rng);
  DistillationData data{Random(model.actor_input_size(), 20, &rng, 1.0), Random(2, 20, &rng, 0.9),
                        Random(2, 20, &rng, 0.5)};
  std::vector<int> cols(20);
  std::iota(cols.begin(), cols.end(), 0);
  const RegressionConfig config;
  const RegressionLoss bc = BehaviourCloningLoss(model, config, theta, data, cols);
  EXPECT_EQ(bc.gradient.tail(model.num_parameters() - model.critic_offset()).norm(), 0.0f);  // actor only
  // v̂ enters the actor with its gradient stopped: the estimator's parameters follow the estimator loss alone, the
  // others the whole loss (which the estimator loss does not depend on).
  auto encoder_and_actor = testing::SpreadIndices(0, model.estimator().offset(), 100);
  const auto actor = testing::SpreadIndices(model.actor().offset(), model.log_std_offset(), 100);
  encoder_and_actor.insert(encoder_and_actor.end(), actor.begin(), actor.end());
  testing::ExpectGradientMatches(
      [&](const Eigen::VectorXf& t) { return BehaviourCloningLoss(model, config, t, data, cols).total; }, theta,
      bc.gradient, encoder_and_actor);
  testing::ExpectGradientMatches(
      [&](const Eigen::VectorXf& t) { return BehaviourCloningLoss(model, config, t, data, cols).estimator; }, theta,
      bc.gradient, testing::SpreadIndices(model.estimator().offset(), model.estimator().end(), 100));
  const Eigen::MatrixXf critic_obs = Random(5, 20, &rng, 1.0);
  const Eigen::VectorXf returns = Random(20, 1, &rng, 2.0);
  const RegressionLoss v = ValueRegressionLoss(model, config, theta, critic_obs, returns, cols);
  EXPECT_EQ(v.gradient.head(model.critic_offset()).norm(), 0.0f);  // critic only
  testing::ExpectGradientMatches(
      [&](const Eigen::VectorXf& t) { return ValueRegressionLoss(model, config, t, critic_obs, returns, cols).total; },
      theta, v.gradient, testing::SpreadIndices(model.critic_offset(), model.num_parameters(), 200));
}

TEST(DistillationTest, BehaviourCloningFitsATeacherAndTheCriticFitsReturns) {
  const ActorCritic model(SmallNetworks());
  TrainingState state = MakeTrainingState(model, 3, 3e-3);
  Rng rng(4);
  // Teacher: a fixed smooth function of the input, inside the tanh range; velocity: another one.
  DistillationData data{Random(model.actor_input_size(), 512, &rng, 1.0), Eigen::MatrixXf(2, 512),
                        Eigen::MatrixXf(2, 512)};
  for (int c = 0; c < 512; ++c) {
    data.teacher_actions(0, c) = 0.8f * std::tanh(data.actor_obs(0, c) - 0.5f * data.actor_obs(6, c));
    data.teacher_actions(1, c) = 0.5f * data.actor_obs(3, c);
    data.true_velocity.col(c) = data.actor_obs.col(c).head(2) * 0.7f;
  }
  RegressionConfig config;
  const int actor_group = model.critic_offset(), critic_group = model.num_parameters() - actor_group;
  const Eigen::VectorXf critic_before = state.theta.tail(critic_group);
  const RegressionStats first = DistillationUpdate(model, config, data, &state);
  RegressionStats last;
  for (int i = 0; i < 30; ++i) last = DistillationUpdate(model, config, data, &state);
  EXPECT_EQ(state.theta.tail(critic_group), critic_before);
  EXPECT_LT(last.action_loss, 0.2 * first.action_loss) << first.action_loss << " → " << last.action_loss;
  EXPECT_LT(last.estimator_loss, 0.2 * first.estimator_loss);
  EXPECT_EQ(state.samples, 31 * 512);

  // Critic: constant reward 0.02 per step, no dones, bootstrap from the critic itself: returns approach 2.
  RolloutBuffer buffer(8, 64, model.actor_input_size(), 5, 2, 2);
  buffer.critic_obs = Random(5, 512, &rng, 1.0);
  buffer.rewards.setConstant(0.02f);
  PpoConfig returns;
  // The actor's Adam moments are not zero after behaviour cloning; fitting the critic must still leave the actor as
  // distilled (it once kept moving it for ~50 steps while those moments decayed).
  ASSERT_GT(state.adam.m.head(actor_group).cwiseAbs().maxCoeff(), 0.0f);
  const Eigen::VectorXf actor_distilled = state.theta.head(actor_group);
  const Eigen::VectorXf actor_moment = state.adam.m.head(actor_group);
  RegressionStats critic_first = CriticFitUpdate(model, config, returns, buffer, buffer.critic_obs.leftCols(8), &state);
  RegressionStats critic_last;
  for (int i = 0; i < 20; ++i) {
    critic_last = CriticFitUpdate(model, config, returns, buffer, buffer.critic_obs.leftCols(8), &state);
  }
  EXPECT_LT(critic_last.value_loss, critic_first.value_loss);
  EXPECT_EQ(state.theta.head(actor_group), actor_distilled);
  EXPECT_EQ(state.adam.m.head(actor_group), actor_moment);
  EXPECT_NE(state.theta.tail(critic_group), critic_before);
}

}  // namespace
}  // namespace locobench::train
