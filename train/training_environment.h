// One training environment: episodes of the robot on the config's terrains, stepped by the episode engine
// (episodes::Episode, the code `locobench run` uses), with the student's network input built by the exported
// package's own ObservationBuilder and actions mapped by its own MapNetworkOutput. So a policy learns from exactly the
// input and drives through exactly the action path its package will have in evaluation.
//
// The engine runs at the physics rate (decimation 1) so that the teacher, builtin:trot, acts at every physics step as
// it does in evaluation (200 Hz); the student acts every `decimation` physics steps and its action is held between
// them, which is what the engine's own decimation does for a 50 Hz policy. Whoever drives an episode, the teacher
// labels every student control step with its action expressed in the student's action space (TeacherLabel).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "episodes/episode.h"
#include "policies/neural/observation_builder.h"
#include "policies/neural/policy_binding.h"
#include "policies/neural/policy_spec.h"
#include "robots/robot_model.h"
#include "terrains/heightfield.h"
#include "train/reward.h"
#include "train/terrain_curriculum.h"
#include "train/training_config.h"

namespace locobench::train {

// What every environment shares, loaded once (immutable).
struct TrainingResources {
  const TrainingConfig* config = nullptr;
  const robots::RobotModel* robot = nullptr;
  policies::neural::PolicySpec student_spec;
  policies::neural::PolicyBinding student_binding;
  nlohmann::json teacher_params;                         // the teacher's tuning, merged (MergeBuiltinParams)
  // One per config terrain, or with a curriculum one per (terrain, level) at index terrain · levels + level;
  // null: flat plane.
  std::vector<std::shared_ptr<terrains::Heightfield>> terrains;
  std::vector<double> terrain_tile_m;             // each one's shorter side (the curriculum's half-tile rule)
  std::vector<double> terrain_cumulative_weight;  // without a curriculum: the draw's
  double foot_radius_m = 0.0;                     // the robot's foot sphere (the swing clearance term's offset)
};

// Builds the shared resources: terrains generated from the config's seed, the teacher's tuning from data_root.
TrainingResources MakeTrainingResources(const TrainingConfig& config, const robots::RobotModel& robot,
                                        const policies::neural::PolicySpec& student_spec,
                                        const std::string& data_root);

// Critic input (ActorCriticConfig::critic_input_size = 242 for the paper's layout): the newest frame of every actor
// term (o^p, command, gait: 45), the privileged state (v_B·2, foot normal forces·0.01, friction, added mass·0.1,
// motor strength) and the 187 scan heights as legged_gym feeds them, clip(h_base − h − 0.5, −1, 1)·5.
int CriticInputSize(const policies::neural::PolicySpec& spec);

// The teacher's action as the student's: the joint targets that give, under the student's PD (kp_s, kd_s), the torque
// the teacher's action gives in the current state, τ = kp (q_t − q) − kd q̇ + τ_ff, in the policy's action space
// a = (q_target − offset)/scale. Unclipped; policy joint order.
Eigen::VectorXd TeacherLabel(const policies::Action& teacher, const robots::RobotState& state,
                             const policies::neural::PolicySpec& spec, const policies::neural::PolicyBinding& binding);

struct StepOutcome {
  RewardBreakdown reward;
  bool done = false;       // the episode ended (fell, diverged, or its time is up)
  bool time_out = false;   // it ended because its time was up (bootstrapped)
  double episode_return = 0.0;  // when done: Σ reward.total of the episode
  int episode_steps = 0;        // when done: its control steps
  bool student_drove = false;   // when done: who drove it
  EpisodeDistance distance;     // when done: what it walked and was asked to (the terrain curriculum's input)
};

class TrainingEnvironment {
 public:
  explicit TrainingEnvironment(const TrainingResources& resources);
  ~TrainingEnvironment();

  // Starts an episode from its seed (terrain, spawn, commands, gait, randomisation, observation noise all drawn
  // from it); the student drives it when `student_drives`, else the teacher. Without `teacher_labels` (and with the
  // student driving) the teacher is not run at all and the labels are zero. `terrain` ≥ 0 picks
  // TrainingResources::terrains[terrain] (the curriculum's cell) instead of the weighted draw; `vx_mps` replaces the
  // config's v_x range (the command curriculum's).
  void BeginEpisode(std::uint64_t episode_seed, bool student_drives, bool teacher_labels = true, int terrain = -1,
                    std::optional<Range> vx_mps = std::nullopt);

  // This control step's inputs: the student's network input (actor_input_size), the critic's (CriticInputSize), the
  // true base velocity v_B (3) and the teacher's label (num_joints, unclipped). Call once per control step.
  void Observe(float* actor_obs, float* critic_obs, float* true_velocity, float* teacher_label);
  // One control step with the student's network output (num_joints values; ignored when the teacher drives). With
  // DaggerConfig::label_mean and the teacher running, teacher_label (if given) is overwritten with the mean of the
  // teacher's labels over the control step's physics steps; a teacher-driven step then acts with the first one and
  // records the mean as its action (last-action observation, action-rate reward).
  StepOutcome Step(const float* student_output, float* teacher_label = nullptr);

  bool student_drives() const { return student_drives_; }
  const episodes::Episode& episode() const { return *episode_; }

 private:
  void ActTeacher();

  const TrainingResources& r_;
  std::unique_ptr<episodes::Episode> episode_;
  std::unique_ptr<policies::Policy> teacher_;
  policies::neural::ObservationBuilder builder_;
  policies::Action teacher_action_;
  bool student_drives_ = false;
  bool teacher_runs_ = true;
  robots::RobotState state_before_;
  Eigen::VectorXd action_, previous_action_;
  Eigen::VectorXd label_;
  const terrains::Heightfield* terrain_ = nullptr;
  double terrain_tile_m_ = 0.0;
  Eigen::Vector2d p_spawn_W_ = Eigen::Vector2d::Zero();
  double commanded_distance_m_ = 0.0;
  double commanded_body_height_m_ = 0.0;
  double episode_return_ = 0.0;
  int episode_steps_ = 0;
};

}  // namespace locobench::train
