#include "train/training_config.h"

#include <algorithm>
#include <cmath>

#include "common/error.h"
#include "common/json_fields.h"
#include "episodes/setup_json.h"
#include "policies/builtin/builtin_policy.h"

namespace locobench::train {

using nlohmann::json;
using Bounds = locobench::Range;

template <class Archive>
void Serialize(Archive* a, CommandRanges* r) {
  a->VisitInterval("vx_mps", &r->vx_mps.lo, &r->vx_mps.hi, Bounds{-5.0, 5.0});
  a->VisitInterval("vy_mps", &r->vy_mps.lo, &r->vy_mps.hi, Bounds{-5.0, 5.0});
  a->VisitInterval("yaw_rate_radps", &r->yaw_rate_radps.lo, &r->yaw_rate_radps.hi, Bounds{-10.0, 10.0});
  a->VisitInterval("frequency_hz", &r->frequency_hz.lo, &r->frequency_hz.hi, Bounds{0.1, 10.0});
  a->VisitInterval("stance_ratio", &r->stance_ratio.lo, &r->stance_ratio.hi, Bounds{0.05, 0.95});
  a->VisitInterval("body_height_offset_m", &r->body_height_offset_m.lo, &r->body_height_offset_m.hi, Bounds{-1.0, 1.0});
  a->VisitInterval("swing_height_m", &r->swing_height_m.lo, &r->swing_height_m.hi, Bounds{0.0, 1.0});
  a->Visit("resample_interval_s", &r->resample_interval_s, Bounds{0.02, 3600.0});
  a->Visit("heading_command", &r->heading_command);
  a->VisitInterval("heading_rad", &r->heading_rad.lo, &r->heading_rad.hi, Bounds{-10.0, 10.0});
  a->Visit("heading_probability", &r->heading_probability, Bounds{0.0, 1.0});
}

template <class Archive>
void Serialize(Archive* a, StudentConfig* s) {
  a->Visit("action_scale", &s->action_scale, Bounds{1e-3, 10.0});
  a->Visit("kp", &s->kp, Bounds{0.0, 1e4});
  a->Visit("kd", &s->kd, Bounds{0.0, 1e3});
  a->Visit("initial_std", &s->initial_std, Bounds{1e-3, 10.0});
  a->Visit("initial_policy", &s->initial_policy);
}

template <class Archive>
void Serialize(Archive* a, RegressionConfig* r) {
  a->Visit("epochs", &r->epochs, Bounds{1, 1000});
  a->Visit("minibatches", &r->minibatches, Bounds{1, 100000});
  a->Visit("estimator_loss_coef", &r->estimator_loss_coef, Bounds{0.0, 1e3});
  a->Visit("max_grad_norm", &r->max_grad_norm, Bounds{1e-6, 1e6});
}

template <class Archive>
void Serialize(Archive* a, DaggerConfig* d) {
  a->Visit("iterations", &d->iterations, Bounds{0, 1000000});
  a->Visit("student_probability_start", &d->student_probability_start, Bounds{0.0, 1.0});
  a->Visit("student_probability_end", &d->student_probability_end, Bounds{0.0, 1.0});
  a->Visit("ramp_iterations", &d->ramp_iterations, Bounds{0, 1000000});
  a->Visit("learning_rate", &d->learning_rate, Bounds{1e-7, 1.0});
  a->Visit("label_mean", &d->label_mean);
  a->Visit("average_decay", &d->average_decay, Bounds{0.0, 0.999});
  a->Nested("regression", &d->regression);
}

template <class Archive>
void Serialize(Archive* a, CriticFitConfig* c) {
  a->Visit("iterations", &c->iterations, Bounds{0, 1000000});
  a->Visit("learning_rate", &c->learning_rate, Bounds{1e-7, 1.0});
  a->Nested("regression", &c->regression);
}

template <class Archive>
void Serialize(Archive* a, CurriculumConfig* c) {
  a->Visit("levels", &c->levels, Bounds{1, 1000});
  a->Visit("initial_max_level", &c->initial_max_level, Bounds{0, 999});
}

template <class Archive>
void Serialize(Archive* a, CommandCurriculumConfig* c) {
  a->VisitInterval("vx_limits_mps", &c->vx_limits_mps.lo, &c->vx_limits_mps.hi, Bounds{-5.0, 5.0});
  a->Visit("step_mps", &c->step_mps, Bounds{1e-3, 5.0});
  a->Visit("reward_fraction", &c->reward_fraction, Bounds{0.0, 1.0});
}

template <class Archive>
void Serialize(Archive* a, PpoConfig* p) {
  a->Visit("clip", &p->clip, Bounds{0.0, 10.0});
  a->Visit("gamma", &p->gamma, Bounds{0.0, 1.0});
  a->Visit("lambda", &p->lambda, Bounds{0.0, 1.0});
  a->Visit("epochs", &p->epochs, Bounds{1, 1000});
  a->Visit("minibatches", &p->minibatches, Bounds{1, 100000});
  a->Visit("desired_kl", &p->desired_kl, Bounds{-1.0, 10.0});
  a->Visit("entropy_coef", &p->entropy_coef, Bounds{0.0, 10.0});
  a->Visit("value_loss_coef", &p->value_loss_coef, Bounds{0.0, 100.0});
  a->Visit("estimator_loss_coef", &p->estimator_loss_coef, Bounds{0.0, 100.0});
  a->Visit("clipped_value_loss", &p->clipped_value_loss);
  a->Visit("max_grad_norm", &p->max_grad_norm, Bounds{1e-6, 1e6});
}

int TrainingConfig::decimation() const {
  return std::max(1, static_cast<int>(std::lround(control_dt_s / physics_dt_s)));
}

int TrainingConfig::control_steps_per_episode() const {
  return std::max(1, static_cast<int>(std::lround(episode_length_s / (decimation() * physics_dt_s))));
}

namespace {

// Overrides of the Table III weights (and of the terms the table lacks, weight 0 by default), by log name.
void ReadRewardWeights(const JsonFields& f, RewardWeights* weights) {
  for (const auto& [name, value] : f.object().items()) {
    if (name == "comment") continue;
    const std::optional<RewardTerm> term = RewardTermByName(name);
    if (!term) {
      std::string names;
      for (int k = 0; k < kNumRewardTerms; ++k) {
        names += (k ? ", " : "") + std::string(RewardTermName(static_cast<RewardTerm>(k)));
      }
      f.Fail(name, "is not a reward term (the terms: " + names + ")");
    }
    weights->weight[static_cast<size_t>(*term)] = f.Number(name, 0.0, -1e6, 1e6);
  }
}

}  // namespace

TrainingConfig ParseTrainingConfig(const json& doc, const std::string& file) {
  JsonFields f(doc, file, "",
               {"schema_version",
                "name",
                "robot",
                "description",
                "seed",
                "environments",
                "steps_per_environment",
                "episode_length_s",
                "physics_dt_s",
                "control_dt_s",
                "terrains",
                "curriculum",
                "commands",
                "package_gait",
                "command_curriculum",
                "initial",
                "randomisation",
                "student",
                "teacher",
                "dagger",
                "critic_fit",
                "ppo",
                "ppo_iterations",
                "ppo_learning_rate",
                "reward_weights",
                "checkpoint_interval"});
  if (f.Has("schema_version") && f.Required("schema_version").Integer() != 1)
    f.Fail("schema_version", "must be 1 (this build reads version 1)");
  TrainingConfig c;
  c.source = doc;
  c.name = f.Required("name").String();
  c.robot = f.Required("robot").String();
  c.description = f.Get<std::string>("description", "");
  if (auto seed = f.Optional("seed")) c.seed = seed->Unsigned();
  c.environments = static_cast<int>(f.Integer("environments", 16, 1, 4096));
  c.steps_per_environment = static_cast<int>(f.Integer("steps_per_environment", 0, 0, 1e6));
  c.episode_length_s = f.Number("episode_length_s", 20.0, 0.02, 3600.0);
  c.physics_dt_s = f.Number("physics_dt_s", 0.005, 1e-4, 0.05);
  c.control_dt_s = f.Number("control_dt_s", 0.02, 1e-4, 1.0);
  const double ratio = c.control_dt_s / c.physics_dt_s;
  if (std::abs(ratio - std::round(ratio)) > 1e-9) f.Fail("control_dt_s", "must be a whole number of physics_dt_s");
  c.ppo_iterations = static_cast<int>(f.Integer("ppo_iterations", 0, 0, 1e7));
  c.ppo_learning_rate = f.Number("ppo_learning_rate", 1e-3, 1e-7, 1.0);
  c.checkpoint_interval = static_cast<int>(f.Integer("checkpoint_interval", 10, 1, 1e7));

  if (!f.Has("terrains") || !f.At("terrains").is_array() || f.At("terrains").empty()) {
    f.Fail("terrains", "must be a non-empty array of {\"terrain\": {...}, \"weight\": w}");
  }
  if (f.Has("curriculum")) {
    ReadJsonObject(f.At("curriculum"), file, "curriculum", &c.curriculum);
    c.curriculum.enabled = true;
    if (c.curriculum.initial_max_level >= c.curriculum.levels) {
      JsonFields(f.At("curriculum"), file, "curriculum")
          .Fail("initial_max_level", "must be below levels (" + std::to_string(c.curriculum.levels) + ")");
    }
    // Every iteration starts fresh episodes and cuts the running ones: with shorter rollouts no episode runs to its
    // end, and the levels could only fall (measured: 64 x 250 steps took the stairs level from 1.1 to 0.07).
    if (c.steps_per_environment > 0 && c.steps_per_environment < c.control_steps_per_episode()) {
      f.Fail("steps_per_environment", "must be at least one episode (" + std::to_string(c.control_steps_per_episode()) +
                                          " control steps) with a curriculum: every iteration starts new episodes, so "
                                          "shorter rollouts would end none by time and levels could only fall");
    }
  }
  const json& terrains = f.At("terrains");
  for (size_t i = 0; i < terrains.size(); ++i) {
    const std::string path = IndexedPath("terrains", i);
    JsonFields t(terrains[i], file, path, {"terrain", "weight"});
    WeightedTerrain w;
    if (!t.Has("terrain")) t.Fail("terrain", "is required");
    if (c.curriculum.enabled && t.At("terrain").is_object() && t.At("terrain").contains("difficulty")) {
      JsonFields(t.At("terrain"), file, FieldPath(path, "terrain"))
          .Fail("difficulty", "is set by the curriculum's level (level / levels): leave it out");
    }
    w.terrain = terrains::ParseTerrainSpec(t.At("terrain"), file, FieldPath(path, "terrain"));
    w.weight = t.Number("weight", 1.0, 1e-9, 1e9);
    c.terrains.push_back(w);
  }
  episodes::RandomisationSection randomisation = episodes::ToSection(c.randomisation);
  if (f.Has("commands")) ReadJsonObject(f.At("commands"), file, "commands", &c.commands);
  if (f.Has("package_gait")) {
    policies::GaitCommand check;  // a suite gait's fields and ranges
    ReadJsonObject(f.At("package_gait"), file, "package_gait", &check);
    c.package_gait = f.At("package_gait");
  }
  if (f.Has("command_curriculum")) {
    ReadJsonObject(f.At("command_curriculum"), file, "command_curriculum", &c.command_curriculum);
    c.command_curriculum.enabled = true;
    const Range& limits = c.command_curriculum.vx_limits_mps;
    // legged_gym's clip would otherwise narrow a range that starts wider than the limits.
    if (c.commands.vx_mps.lo < limits.lo || c.commands.vx_mps.hi > limits.hi) {
      JsonFields(f.At("command_curriculum"), file, "command_curriculum")
          .Fail("vx_limits_mps", "must contain commands.vx_mps [" + FormatNumber(c.commands.vx_mps.lo) + ", " +
                                     FormatNumber(c.commands.vx_mps.hi) + "]");
    }
  }
  if (f.Has("initial")) ReadJsonObject(f.At("initial"), file, "initial", &c.initial);
  if (f.Has("randomisation")) ReadJsonObject(f.At("randomisation"), file, "randomisation", &randomisation);
  if (f.Has("student")) ReadJsonObject(f.At("student"), file, "student", &c.student);
  if (f.Has("dagger")) ReadJsonObject(f.At("dagger"), file, "dagger", &c.dagger);
  if (f.Has("critic_fit")) ReadJsonObject(f.At("critic_fit"), file, "critic_fit", &c.critic_fit);
  if (f.Has("ppo")) ReadJsonObject(f.At("ppo"), file, "ppo", &c.ppo);
  if (f.Has("reward_weights")) ReadRewardWeights(JsonFields(f.At("reward_weights"), file, "reward_weights"), &c.reward);
  c.randomisation = episodes::FromSection(randomisation);
  if (f.Has("teacher")) {
    JsonFields t(f.At("teacher"), file, "teacher", {"policy", "params"});
    c.teacher.policy = t.Get<std::string>("policy", c.teacher.policy);
    if (c.teacher.policy.rfind("builtin:", 0) != 0) {
      t.Fail("policy", "must be a built-in controller (builtin:trot); got '" + c.teacher.policy + "'");
    }
    if (t.Has("params")) c.teacher.params = t.At("params");
    // Checked now, as a suite's params are, rather than when the first environment is made.
    policies::builtin::CheckBuiltinParams(c.teacher.policy, c.teacher.params, file, "teacher.params");
  }
  return c;
}

TrainingConfig LoadTrainingConfig(const std::string& path) {
  return ParseTrainingConfig(ReadJsonFile(path, "the training config"), path);
}

}  // namespace locobench::train
