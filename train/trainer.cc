#include "train/trainer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <numeric>
#include <sstream>
#include <thread>

#include "common/error.h"
#include "common/input_file.h"
#include "common/json_fields.h"
#include "common/output_file.h"
#include "common/random.h"
#include "policies/neural/ask1_actor.h"
#include "policies/neural/onnx_model.h"
#include "reports/plots.h"
#include "train/checkpoint.h"
#include "train/command_curriculum.h"
#include "train/student_policy.h"
#include "train/training_environment.h"

namespace locobench::train {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

enum class Phase { kDagger, kCriticFit, kPpo, kDone };

const char* PhaseName(Phase p) {
  switch (p) {
    case Phase::kDagger: return "dagger";
    case Phase::kCriticFit: return "critic_fit";
    case Phase::kPpo: return "ppo";
    case Phase::kDone: return "done";
  }
  return "";
}

// The phase of overall iteration `i` and the iteration within it.
Phase PhaseOf(const TrainingConfig& c, std::int64_t i, std::int64_t* within) {
  const std::int64_t ends[] = {c.dagger.iterations, c.dagger.iterations + c.critic_fit.iterations,
                               c.dagger.iterations + c.critic_fit.iterations + c.ppo_iterations};
  const Phase phases[] = {Phase::kDagger, Phase::kCriticFit, Phase::kPpo};
  std::int64_t start = 0;
  for (int k = 0; k < 3; ++k) {
    if (i < ends[k]) {
      *within = i - start;
      return phases[k];
    }
    start = ends[k];
  }
  *within = 0;
  return Phase::kDone;
}

std::int64_t TotalIterations(const TrainingConfig& c) {
  return c.dagger.iterations + c.critic_fit.iterations + c.ppo_iterations;
}

double StudentProbability(const DaggerConfig& d, std::int64_t within) {
  if (d.ramp_iterations <= 0) return d.student_probability_end;
  const double ramp = std::min(1.0, static_cast<double>(within) / d.ramp_iterations);
  return d.student_probability_start + (d.student_probability_end - d.student_probability_start) * ramp;
}

// Calls fn(i) for i in [0, n) on `jobs` threads, i spread round-robin; returns when all are done.
void ParallelFor(int jobs, int n, const std::function<void(int)>& fn) {
  if (jobs <= 1 || n <= 1) {
    for (int i = 0; i < n; ++i) fn(i);
    return;
  }
  std::vector<std::thread> threads;
  for (int j = 1; j < std::min(jobs, n); ++j) {
    threads.emplace_back([&, j] {
      for (int i = j; i < n; i += jobs) fn(i);
    });
  }
  for (int i = 0; i < n; i += jobs) fn(i);
  for (auto& t : threads) t.join();
}

struct EpisodeTally {
  int episodes = 0, falls = 0;
  double length_s = 0.0, return_sum = 0.0;
  void Add(const StepOutcome& o, double control_dt_s) {
    ++episodes;
    falls += o.time_out ? 0 : 1;
    length_s += o.episode_steps * control_dt_s;
    return_sum += o.episode_return;
  }
  json ToJson() const {
    if (episodes == 0) return json{{"episodes", 0}};
    return {{"episodes", episodes},
            {"fall_fraction", static_cast<double>(falls) / episodes},
            {"mean_length_s", length_s / episodes},
            {"mean_return", return_sum / episodes}};
  }
};

class TrainingRun {
 public:
  TrainingRun(const TrainingConfig& config, const robots::RobotModel& robot, const TrainerOptions& options)
      : c_(config),
        robot_(robot),
        o_(options),
        model_(ModelConfig(config)),
        ppo_(model_, PpoWithThreads(config, options)),
        vx_mps_(config.commands.vx_mps) {}

  TrainerResult Run();

 private:
  static ActorCriticConfig ModelConfig(const TrainingConfig& c) {
    ActorCriticConfig m;
    m.initial_std = c.student.initial_std;
    m.actor_output_gain = 0.01f;  // an untrained student starts near the default pose
    return m;
  }
  static PpoConfig PpoWithThreads(const TrainingConfig& c, const TrainerOptions& o) {
    PpoConfig p = c.ppo;
    p.num_threads = std::max(1, o.jobs);
    return p;
  }
  RegressionConfig WithThreads(RegressionConfig r) const {
    r.num_threads = std::max(1, o_.jobs);
    return r;
  }
  json Provenance(const std::string& phase) const;
  void StartFromPackage(const std::string& dir);
  json Iterate(Phase phase, std::int64_t within);
  void Collect(Phase phase, std::int64_t within, json* log);
  void SaveCheckpoint();
  // The actor the student acts with and the run exports: DAgger's average when it keeps one.
  Eigen::VectorXf StudentTheta() const;
  void WritePolicy(const std::string& dir, const std::string& phase) const;
  void PlotCurves() const;

  const TrainingConfig& c_;
  const robots::RobotModel& robot_;
  TrainerOptions o_;
  ActorCritic model_;
  Ppo ppo_;
  TrainingState state_;
  TrainingResources resources_;
  std::vector<std::unique_ptr<TrainingEnvironment>> envs_;
  std::unique_ptr<RolloutBuffer> buffer_;
  Eigen::MatrixXf labels_;
  // The terrain curriculum: each environment's terrain (column) and level; empty without one.
  std::vector<int> column_, level_;
  Range vx_mps_;              // the commands' v_x range: the config's, widened by the command curriculum
  double wall_time_s_ = 0.0;  // of earlier calls (from the checkpoint) plus this one's finished iterations
  std::vector<json> log_;
};

json TrainingRun::Provenance(const std::string& phase) const {
  return {{"method", "locobench train (docs/training.md): DAgger from " + c_.teacher.policy +
                         ", critic fitted to the distilled policy's returns, then PPO (asymmetric actor-critic)"},
          {"architecture", "Ask1 paper Table II: history encoder [256,128,64] ELU → h (32); estimator [256,128,64] ELU "
                           "→ v̂ (3); actor [256,128,64] ELU on [h, v̂, command, gait] → tanh → 12"},
          {"phase", phase},
          {"build", o_.build},
          {"iterations", state_.iteration},
          {"samples", state_.samples},
          {"wall_time_s", wall_time_s_},
          {"config", c_.source},
          {"dagger_iterations", std::min<std::int64_t>(state_.iteration, c_.dagger.iterations)},
          {"ppo_iterations", std::max<std::int64_t>(0, state_.iteration - c_.dagger.iterations - c_.critic_fit.iterations)}};
}

void TrainingRun::StartFromPackage(const std::string& dir) {
  const std::string policy_json = dir + "/policy.json";
  const json package =
      ParseJson(ReadInputFile(policy_json, "the initial policy (student.initial_policy)"), policy_json);
  // The weights mean something only for the same inputs, outputs and action interface.
  const json student = StudentPolicyJson(c_, robot_, json::object());
  for (const char* key : {"robot", "joints", "observation", "action", "control_dt_s"}) {
    if (package.value(key, json()) != student[key]) {
      throw InputError(policy_json, key,
                       "differs from this config's student (" + student[key].dump() +
                           "): student.initial_policy must be a package of the same interface");
    }
  }
  const auto onnx = policies::neural::OnnxModel::Load(dir + "/" + package.at("model").value("onnx", kStudentOnnxFile));
  model_.SetFromAsk1ActorWeights(policies::neural::ReadAsk1ActorWeights(model_.config().actor, *onnx), &state_.theta);
}

void TrainingRun::WritePolicy(const std::string& dir, const std::string& phase) const {
  WriteStudentPolicy(dir, c_, robot_, model_, StudentTheta(), Provenance(phase));
}

Eigen::VectorXf TrainingRun::StudentTheta() const {
  Eigen::VectorXf theta = state_.theta;
  if (state_.actor_average.size() > 0) theta.head(state_.actor_average.size()) = state_.actor_average;
  return theta;
}

void TrainingRun::Collect(Phase phase, std::int64_t within, json* log) {
  const int E = c_.environments, T = c_.rollout_steps();
  RolloutBuffer& b = *buffer_;
  const bool dagger = phase == Phase::kDagger;
  const double p_student = dagger ? StudentProbability(c_.dagger, within) : 1.0;
  const std::uint64_t iteration_seed = MixSeed(MixSeed(c_.seed, HashName("train.episodes")), state_.iteration);
  std::vector<int> episode_index(static_cast<size_t>(E), 0);
  auto begin = [&](int e) {
    const std::uint64_t seed = MixSeed(MixSeed(iteration_seed, e), episode_index[static_cast<size_t>(e)]++);
    Rng driver(MixSeed(seed, HashName("train.driver")));
    const int terrain =
        level_.empty() ? -1 : column_[static_cast<size_t>(e)] * c_.curriculum.levels + level_[static_cast<size_t>(e)];
    envs_[static_cast<size_t>(e)]->BeginEpisode(seed, driver.Uniform(0.0, 1.0) < p_student, dagger, terrain, vx_mps_);
  };
  // legged_gym moves an environment's level when its episode ends (not when the iteration cuts it).
  std::vector<int> ups(static_cast<size_t>(E), 0), downs(static_cast<size_t>(E), 0);
  auto promote = [&](int e, const StepOutcome& o) {
    if (level_.empty()) return;
    const auto k = static_cast<size_t>(e);
    Rng rng(MixSeed(MixSeed(iteration_seed, e),
                    HashName("train.curriculum") + static_cast<std::uint64_t>(episode_index[k])));
    const int before = level_[k];
    level_[k] = NextLevel(before, o.distance, c_.curriculum, &rng);
    ups[k] += level_[k] > before ? 1 : 0;
    downs[k] += level_[k] < before ? 1 : 0;
  };
  ParallelFor(o_.jobs, E, begin);

  const Eigen::VectorXf student_theta = dagger ? StudentTheta() : Eigen::VectorXf();
  std::vector<StepOutcome> outcomes(static_cast<size_t>(E));
  std::array<double, kNumRewardTerms> term_sums{};
  double total_sum = 0.0;  // the rewards themselves (the buffer's have the time-outs' bootstrap added)
  EpisodeTally student, teacher;
  Eigen::VectorXf rewards(E), dones(E), time_outs(E);
  for (int t = 0; t < T; ++t) {
    const Eigen::Index col0 = static_cast<Eigen::Index>(t) * E;
    ParallelFor(o_.jobs, E, [&](int e) {
      envs_[static_cast<size_t>(e)]->Observe(b.actor_obs.col(col0 + e).data(), b.critic_obs.col(col0 + e).data(),
                                             b.true_velocity.col(col0 + e).data(), labels_.col(col0 + e).data());
    });
    if (dagger) {
      b.StepBlock(b.actions, t) = ppo_.MeanActions(student_theta, b.StepBlock(b.actor_obs, t));
    } else {
      ppo_.Act(&state_, &b, t);
    }
    ParallelFor(o_.jobs, E, [&](int e) {
      outcomes[static_cast<size_t>(e)] =
          envs_[static_cast<size_t>(e)]->Step(b.actions.col(col0 + e).data(), labels_.col(col0 + e).data());
      if (outcomes[static_cast<size_t>(e)].done) promote(e, outcomes[static_cast<size_t>(e)]);
      if (outcomes[static_cast<size_t>(e)].done && t + 1 < T) begin(e);
    });
    for (int e = 0; e < E; ++e) {
      const StepOutcome& o = outcomes[static_cast<size_t>(e)];
      rewards[e] = static_cast<float>(o.reward.total);
      total_sum += o.reward.total;
      for (int k = 0; k < kNumRewardTerms; ++k) term_sums[k] += o.reward.weighted[k];
      const bool cut = !o.done && t + 1 == T;  // the iteration ends it: a time-out, not a finished episode
      dones[e] = o.done || cut ? 1.0f : 0.0f;
      time_outs[e] = (o.done && o.time_out) || cut ? 1.0f : 0.0f;
      if (o.done) (o.student_drove ? student : teacher).Add(o, c_.control_dt_s);
    }
    b.RecordStep(t, rewards, dones, time_outs, c_.ppo.gamma);
  }
  json terms = json::object();
  const double samples = static_cast<double>(b.size());
  for (int k = 0; k < kNumRewardTerms; ++k) {
    terms[RewardTermName(static_cast<RewardTerm>(k))] = term_sums[k] / samples / c_.control_dt_s;
  }
  if (!level_.empty()) {
    (*log)["terrain_moves"] = {{"up", std::accumulate(ups.begin(), ups.end(), 0)},
                               {"down", std::accumulate(downs.begin(), downs.end(), 0)}};
  }
  if (c_.command_curriculum.enabled) {
    // The mean tracking_lin_vel value (weighted = weight · dt · value), in [0, 1].
    const auto k = static_cast<size_t>(RewardTerm::kLinearVelocityTracking);
    const double fraction = term_sums[k] / samples / (c_.reward.weight[k] * c_.control_dt_s);
    (*log)["command_vx_mps"] = {vx_mps_.lo, vx_mps_.hi};
    (*log)["tracking_lin_vel_fraction"] = fraction;
    vx_mps_ = NextVxRange(vx_mps_, fraction, c_.command_curriculum);
  }
  (*log)["student_probability"] = p_student;
  (*log)["reward_per_s"] = terms;
  (*log)["reward_total_per_s"] = total_sum / samples / c_.control_dt_s;
  (*log)["student_episodes"] = student.ToJson();
  (*log)["teacher_episodes"] = teacher.ToJson();
}

json TrainingRun::Iterate(Phase phase, std::int64_t within) {
  json log;
  log["iteration"] = state_.iteration;
  log["phase"] = PhaseName(phase);
  const auto t0 = std::chrono::steady_clock::now();
  Collect(phase, within, &log);
  const auto t1 = std::chrono::steady_clock::now();
  RolloutBuffer& b = *buffer_;
  const Eigen::MatrixXf& last_critic_obs = b.StepBlock(b.critic_obs, b.num_steps() - 1);
  if (phase == Phase::kDagger) {
    // Per joint: how often the teacher's label is outside the tanh range, and its spread (choosing action_scale).
    json clipped_per_joint = json::array(), label_std = json::array();
    for (int k = 0; k < labels_.rows(); ++k) {
      const Eigen::ArrayXf row = labels_.row(k).transpose().array();
      clipped_per_joint.push_back((row.abs() > 1.0f).cast<double>().mean());
      label_std.push_back(std::sqrt((row - row.mean()).square().cast<double>().mean()));
    }
    log["clipped_label_fraction_per_joint"] = clipped_per_joint;
    log["label_std_per_joint"] = label_std;
    DistillationData data{b.actor_obs, labels_, b.true_velocity};
    const int clipped = ClipToActionRange(&data.teacher_actions);
    state_.learning_rate = c_.dagger.learning_rate;
    Eigen::VectorXf& average = state_.actor_average;
    const double d = c_.dagger.average_decay;
    if (d > 0.0 && average.size() == 0) average = state_.theta.head(model_.critic_offset());
    const RegressionStats s = DistillationUpdate(model_, WithThreads(c_.dagger.regression), data, &state_);
    if (average.size() > 0) {
      average = static_cast<float>(d) * average + static_cast<float>(1.0 - d) * state_.theta.head(average.size());
    }
    state_.iteration += 1;
    log["clipped_label_fraction"] = static_cast<double>(clipped) / static_cast<double>(data.teacher_actions.size());
    log["action_loss"] = s.action_loss;
    log["estimator_loss"] = s.estimator_loss;
  } else if (phase == Phase::kCriticFit) {
    state_.learning_rate = c_.critic_fit.learning_rate;
    const RegressionStats s =
        CriticFitUpdate(model_, WithThreads(c_.critic_fit.regression), c_.ppo, b, last_critic_obs, &state_);
    state_.iteration += 1;
    state_.samples += b.size();
    log["value_loss"] = s.value_loss;
  } else {
    const PpoStats s = ppo_.Update(&state_, b, last_critic_obs);
    log["surrogate_loss"] = s.surrogate_loss;
    log["value_loss"] = s.value_loss;
    log["entropy"] = s.entropy;
    log["estimator_loss"] = s.estimator_loss;
    log["kl"] = s.kl;
    log["clip_fraction"] = s.clip_fraction;
    log["mean_return"] = s.mean_return;
  }
  const auto t2 = std::chrono::steady_clock::now();
  const double collect_s = std::chrono::duration<double>(t1 - t0).count();
  const double update_s = std::chrono::duration<double>(t2 - t1).count();
  wall_time_s_ += collect_s + update_s;
  log["learning_rate"] = state_.learning_rate;
  log["action_std"] = model_.log_std(state_.theta).array().exp().mean();
  log["samples"] = state_.samples;
  log["collect_s"] = collect_s;
  log["update_s"] = update_s;
  log["samples_per_s"] = static_cast<double>(b.size()) / (collect_s + update_s);
  log["wall_time_s"] = wall_time_s_;
  if (level_.empty()) {
    log["terrain_level"] = nullptr;
  } else {
    // Mean level over all environments, and per terrain (column) as the config lists them.
    json per_terrain = json::array();
    for (double mean : MeanLevelPerColumn(column_, level_, static_cast<int>(c_.terrains.size()))) {
      per_terrain.push_back(std::isnan(mean) ? json(nullptr) : json(mean));
    }
    log["terrain_level"] = std::accumulate(level_.begin(), level_.end(), 0.0) / static_cast<double>(level_.size());
    log["terrain_level_per_terrain"] = per_terrain;
  }
  return log;
}

void TrainingRun::SaveCheckpoint() {
  json caller{{"wall_time_s", wall_time_s_}};
  if (!level_.empty()) caller["terrain_levels"] = level_;
  if (c_.command_curriculum.enabled) caller["command_vx_mps"] = {vx_mps_.lo, vx_mps_.hi};
  Checkpoint checkpoint{state_, {}, caller.dump()};
  WriteCheckpoint(o_.out_dir + "/checkpoint.lbtrain", checkpoint);
}

double LogNumber(const json& line, const std::string& a, const std::string& b = "") {
  const json* v = line.contains(a) ? &line[a] : nullptr;
  if (v && !b.empty()) v = v->contains(b) ? &(*v)[b] : nullptr;
  return v && v->is_number() ? v->get<double>() : std::nan("");
}

void TrainingRun::PlotCurves() const {
  std::vector<double> x;
  for (const json& l : log_) x.push_back(l.value("iteration", 0.0));
  auto column = [&](const std::string& a, const std::string& b = "") {
    std::vector<double> y;
    for (const json& l : log_) y.push_back(LogNumber(l, a, b));
    return y;
  };
  std::vector<reports::LearningCurvePanel> panels{
      {"total reward (per second of episode)", "reward / s", {{"total", column("reward_total_per_s")}}},
      {"tracking reward terms", "reward / s",
       {{"tracking_lin_vel", column("reward_per_s", "tracking_lin_vel")},
        {"tracking_ang_vel", column("reward_per_s", "tracking_ang_vel")}}},
      {"episode length (ended episodes)", "s",
       {{"student", column("student_episodes", "mean_length_s")},
        {"teacher", column("teacher_episodes", "mean_length_s")}}},
      {"fall fraction (ended episodes)", "",
       {{"student", column("student_episodes", "fall_fraction")},
        {"teacher", column("teacher_episodes", "fall_fraction")}}},
      {"losses", "",
       {{"action (DAgger)", column("action_loss")},
        {"estimator", column("estimator_loss")},
        {"value", column("value_loss")}}},
      {"samples per second", "samples / s", {{"", column("samples_per_s")}}},
  };
  reports::PlotLearningCurves(x, panels, c_.name + ": learning curves", o_.out_dir + "/learning_curves.png");
}

std::vector<json> ReadLog(const std::string& path, std::int64_t before_iteration) {
  std::vector<json> lines;
  if (!std::filesystem::exists(path)) return lines;
  std::istringstream in(ReadInputFile(path, "the training log"));
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    json j = ParseJson(line, path);
    if (j.value("iteration", std::int64_t{0}) < before_iteration) lines.push_back(std::move(j));
  }
  return lines;
}

TrainerResult TrainingRun::Run() {
  fs::create_directories(o_.out_dir);
  const std::string checkpoint_path = o_.out_dir + "/checkpoint.lbtrain";
  const std::string log_path = o_.out_dir + "/train_log.jsonl";
  if (o_.resume) {
    if (!fs::exists(checkpoint_path)) {
      throw InputError(checkpoint_path, "", "nothing to resume: no checkpoint in the output directory");
    }
    Checkpoint checkpoint = ReadCheckpoint(checkpoint_path);
    if (checkpoint.state.theta.size() != model_.num_parameters()) {
      throw InputError(checkpoint_path, "parameters", "does not match this config's networks");
    }
    state_ = std::move(checkpoint.state);
    const json caller = ParseJson(checkpoint.caller_state, checkpoint_path);
    wall_time_s_ = caller.value("wall_time_s", 0.0);
    if (c_.curriculum.enabled) {
      if (!caller.contains("terrain_levels") || !caller["terrain_levels"].is_array() ||
          caller["terrain_levels"].size() != static_cast<size_t>(c_.environments)) {
        throw InputError(checkpoint_path, "caller_state", "no terrain levels for this config's curriculum");
      }
      level_ = caller["terrain_levels"].get<std::vector<int>>();
    }
    // A run may take up the command curriculum when resumed: it starts from the config's range.
    if (c_.command_curriculum.enabled && caller.contains("command_vx_mps")) {
      const json& vx = caller["command_vx_mps"];
      if (!vx.is_array() || vx.size() != 2 || !vx[0].is_number() || !vx[1].is_number()) {
        throw InputError(checkpoint_path, "caller_state", "command_vx_mps must be [lo, hi]");
      }
      vx_mps_ = {vx[0].get<double>(), vx[1].get<double>()};
    }
    // Lines of iterations after the checkpoint were not kept: they are run again.
    log_ = ReadLog(log_path, state_.iteration);
  } else {
    if (fs::exists(checkpoint_path)) {
      throw InputError(o_.out_dir, "", "holds a training run already: pass --resume to continue it, or another --out");
    }
    state_ = MakeTrainingState(model_, c_.seed, c_.dagger.learning_rate);
    if (!c_.student.initial_policy.empty()) StartFromPackage(c_.student.initial_policy);
    if (c_.curriculum.enabled) {
      Rng rng(MixSeed(c_.seed, HashName("train.curriculum")));
      level_ = InitialLevels(c_.environments, c_.curriculum, &rng);
    }
  }
  if (c_.curriculum.enabled) {
    std::vector<double> weights;
    for (const WeightedTerrain& t : c_.terrains) weights.push_back(t.weight);
    column_ = AssignColumns(weights, c_.environments);
  }
  WriteFileAtomically(o_.out_dir + "/config.json", c_.source.dump(2) + "\n");
  {
    std::string text;
    for (const json& l : log_) text += l.dump() + "\n";
    WriteFileAtomically(log_path, text);
  }

  // The package the environments read their input layout from is the one the run exports.
  const std::string policy_dir = o_.out_dir + "/policy";
  WritePolicy(policy_dir, "start");
  resources_ = MakeTrainingResources(c_, robot_, policies::neural::LoadPolicySpec(policy_dir + "/policy.json"),
                                     o_.data_root);
  LOCO_DEMAND(CriticInputSize(resources_.student_spec) == model_.critic_input_size(),
              "critic input layout and network disagree");
  LOCO_DEMAND(resources_.student_spec.observation_size() == model_.actor_input_size(),
              "actor input layout and network disagree");
  for (int e = 0; e < c_.environments; ++e) envs_.push_back(std::make_unique<TrainingEnvironment>(resources_));
  buffer_ = std::make_unique<RolloutBuffer>(c_.environments, c_.rollout_steps(), model_.actor_input_size(),
                                            model_.critic_input_size(), model_.action_size(), model_.velocity_size());
  labels_.resize(model_.action_size(), buffer_->size());

  RefuseNonRegularTarget(log_path);
  std::ofstream log_file(log_path, std::ios::app);
  const std::int64_t total = TotalIterations(c_);
  int done_here = 0;
  while (state_.iteration < total) {
    if (o_.stop && o_.stop->load()) break;
    if (o_.max_iterations > 0 && done_here >= o_.max_iterations) break;
    std::int64_t within = 0;
    const Phase phase = PhaseOf(c_, state_.iteration, &within);
    if (phase == Phase::kCriticFit && within == 0) {
      // The distilled actor is the average, when DAgger kept one; the critic fit and PPO go on from it.
      if (state_.actor_average.size() > 0) {
        state_.theta.head(state_.actor_average.size()) = state_.actor_average;
        state_.actor_average.resize(0);
      }
      WritePolicy(o_.out_dir + "/policy-distilled", "distilled");
      // PPO's exploration noise starts here; the critic learns the returns of the policy PPO will sample.
      state_.theta.segment(model_.log_std_offset(), model_.action_size()).setConstant(
          static_cast<float>(std::log(c_.student.initial_std)));
    }
    if (phase == Phase::kPpo && within == 0) state_.learning_rate = c_.ppo_learning_rate;
    json line = Iterate(phase, within);
    log_file << line.dump() << "\n" << std::flush;
    log_.push_back(line);
    ++done_here;
    if (o_.progress) {
      std::fprintf(stderr, "\r[%s] iteration %lld/%lld %s: %.0f samples/s, %.2fM samples, %.0f s",
                   c_.name.c_str(), static_cast<long long>(state_.iteration), static_cast<long long>(total),
                   PhaseName(phase), line.value("samples_per_s", 0.0), state_.samples / 1e6, wall_time_s_);
      std::fflush(stderr);
    }
    if (state_.iteration % c_.checkpoint_interval == 0 || state_.iteration == total) {
      SaveCheckpoint();
      WritePolicy(policy_dir, PhaseName(phase));
      PlotCurves();
    }
  }
  if (o_.progress) std::fprintf(stderr, "\n");
  SaveCheckpoint();
  WritePolicy(policy_dir, state_.iteration >= total ? "final" : "interrupted");
  if (!log_.empty()) PlotCurves();
  // A run of DAgger alone has no critic-fit iteration to write it at.
  if (state_.iteration >= c_.dagger.iterations && !fs::exists(o_.out_dir + "/policy-distilled")) {
    WritePolicy(o_.out_dir + "/policy-distilled", "distilled");
  }
  return {state_.iteration, state_.samples, wall_time_s_, state_.iteration >= total};
}

}  // namespace

TrainerResult RunTraining(const TrainingConfig& config, const robots::RobotModel& robot, const TrainerOptions& options) {
  TrainingRun run(config, robot, options);
  return run.Run();
}

}  // namespace locobench::train
