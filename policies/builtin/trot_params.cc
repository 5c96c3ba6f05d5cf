#include "policies/builtin/trot_params.h"

#include <nlohmann/json.hpp>
#include <set>

#include "common/error.h"

namespace locobench::policies::builtin {
namespace {

// One visit function per struct drives reading and writing (like Drake's Serialize/DRAKE_NVP), so the two can never
// disagree about a field's name.
class Reader {
 public:
  Reader(const nlohmann::json& j, std::string file, std::string prefix)
      : j_(j), file_(std::move(file)), prefix_(std::move(prefix)) {
    if (!j_.is_object()) throw InputError(file_, prefix_, "expected a JSON object");
  }
  ~Reader() = default;

  template <typename T>
  void operator()(const char* key, T* value) {
    seen_.insert(key);
    auto it = j_.find(key);
    if (it == j_.end()) return;
    try {
      *value = it->template get<T>();
    } catch (const nlohmann::json::exception&) {
      throw InputError(file_, prefix_ + "." + key, "wrong type");
    }
  }
  template <typename S>
  void Nested(const char* key, S* sub) {
    seen_.insert(key);
    auto it = j_.find(key);
    if (it == j_.end()) return;
    Reader r(*it, file_, prefix_ + "." + key);
    Visit(r, sub);
    r.CheckUnknown();
  }
  void CheckUnknown() const {
    for (auto it = j_.begin(); it != j_.end(); ++it) {
      if (!seen_.count(it.key()) && it.key() != "comment") {
        throw InputError(file_, prefix_ + "." + it.key(), "unknown parameter");
      }
    }
  }

 private:
  const nlohmann::json& j_;
  std::string file_, prefix_;
  std::set<std::string> seen_;
};

class Writer {
 public:
  template <typename T>
  void operator()(const char* key, T* value) {
    j[key] = *value;
  }
  template <typename S>
  void Nested(const char* key, S* sub) {
    Writer w;
    Visit(w, sub);
    j[key] = w.j;
  }
  nlohmann::json j = nlohmann::json::object();
};

template <typename V>
void Visit(V& v, BodyPdGains* p) {
  v("kp_height", &p->kp_height);
  v("kd_height", &p->kd_height);
  v("kp_attitude", &p->kp_attitude);
  v("kd_attitude", &p->kd_attitude);
  v("kd_yaw_rate", &p->kd_yaw_rate);
  v("kd_velocity", &p->kd_velocity);
}

template <typename V>
void Visit(V& v, StanceForceParams* p) {
  v("friction_coefficient", &p->friction_coefficient);
  v("regularisation", &p->regularisation);
  v("min_weight", &p->min_weight);
  v("moment_weight", &p->moment_weight);
}

template <typename V>
void Visit(V& v, VelocityEstimatorParams* p) {
  v("time_constant_s", &p->time_constant_s);
  v("min_weight", &p->min_weight);
}

template <typename V>
void Visit(V& v, TrotParams* p) {
  v("gait", &p->gait);
  v("frequency_hz", &p->frequency_hz);
  v("stance_ratio", &p->stance_ratio);
  v("swing_height_m", &p->swing_height_m);
  v("contact_sigma", &p->contact_sigma);
  v("use_gait_command", &p->use_gait_command);
  v("stand_time_s", &p->stand_time_s);
  v("control_rate_hz", &p->control_rate_hz);
  v("stance_width_m", &p->stance_width_m);
  v("stance_length_m", &p->stance_length_m);
  v("stance_x_offset_m", &p->stance_x_offset_m);
  v("body_height_m", &p->body_height_m);
  v("estimate_ground_slope", &p->estimate_ground_slope);
  v("ground_slope_time_constant_s", &p->ground_slope_time_constant_s);
  v("max_ground_slope", &p->max_ground_slope);
  v("velocity_feedback_s", &p->velocity_feedback_s);
  v("max_feedback_step_m", &p->max_feedback_step_m);
  v("stance_velocity_gain", &p->stance_velocity_gain);
  v("velocity_integral_gain", &p->velocity_integral_gain);
  v("max_velocity_correction_mps", &p->max_velocity_correction_mps);
  v("yaw_rate_gain", &p->yaw_rate_gain);
  v("yaw_rate_integral_gain", &p->yaw_rate_integral_gain);
  v("max_yaw_rate_correction_radps", &p->max_yaw_rate_correction_radps);
  v("max_linear_accel_mps2", &p->max_linear_accel_mps2);
  v("max_yaw_accel_radps2", &p->max_yaw_accel_radps2);
  v("stance_kp", &p->stance_kp);
  v("stance_kd", &p->stance_kd);
  v("swing_kp", &p->swing_kp);
  v("swing_kd", &p->swing_kd);
  v("force_feed_forward", &p->force_feed_forward);
  v("damping_feed_forward", &p->damping_feed_forward);
  v("extension_ratio", &p->extension_ratio);
  v("attitude_target_blend", &p->attitude_target_blend);
  v.Nested("body", &p->body);
  v.Nested("force", &p->force);
  v.Nested("estimator", &p->estimator);
  v("privileged", &p->privileged);
}

template <typename V>
void Visit(V& v, StandParams* p) {
  v("control_rate_hz", &p->control_rate_hz);
  v("kp", &p->kp);
  v("kd", &p->kd);
  v("gravity_feed_forward", &p->gravity_feed_forward);
}

void CheckTrot(const TrotParams& p, const std::string& file) {
  if (!(p.frequency_hz > 0.0)) throw InputError(file, "trot.frequency_hz", "must be positive");
  if (!(p.control_rate_hz > 0.0)) throw InputError(file, "trot.control_rate_hz", "must be positive");
  if (!(p.stance_ratio > 0.0 && p.stance_ratio < 1.0)) throw InputError(file, "trot.stance_ratio", "must be in (0, 1)");
  if (!(p.extension_ratio > 0.0 && p.extension_ratio <= 1.0)) {
    throw InputError(file, "trot.extension_ratio", "must be in (0, 1]");
  }
  if (!(p.estimator.time_constant_s > 0.0)) throw InputError(file, "trot.estimator.time_constant_s", "must be positive");
  if (p.gait != "trot" && p.gait != "pace" && p.gait != "bound" && p.gait != "pronk") {
    throw InputError(file, "trot.gait", "must be one of trot, pace, bound, pronk");
  }
}

}  // namespace

// Both read into a copy and assign only on success: a rejected file leaves the parameters as they were.
void FromJson(const nlohmann::json& j, TrotParams* params, const std::string& file) {
  TrotParams p = *params;
  Reader r(j, file, "trot");
  Visit(r, &p);
  r.CheckUnknown();
  CheckTrot(p, file);
  *params = p;
}

void FromJson(const nlohmann::json& j, StandParams* params, const std::string& file) {
  StandParams p = *params;
  Reader r(j, file, "stand");
  Visit(r, &p);
  r.CheckUnknown();
  if (!(p.control_rate_hz > 0.0)) throw InputError(file, "stand.control_rate_hz", "must be positive");
  *params = p;
}

nlohmann::json ToJson(const TrotParams& params) {
  Writer w;
  TrotParams copy = params;
  Visit(w, &copy);
  return w.j;
}

nlohmann::json ToJson(const StandParams& params) {
  Writer w;
  StandParams copy = params;
  Visit(w, &copy);
  return w.j;
}

}  // namespace locobench::policies::builtin
