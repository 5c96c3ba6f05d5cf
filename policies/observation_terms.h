// The observation-term catalogue: everything a policy may read at a control step, one list for built-in controllers
// (Policy::required_terms) and neural policies (policy.json "observation" terms; docs/policies.md). The episode
// engine fills the privileged terms only for the policies that declare them.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace locobench::policies {

enum class ObsTerm {
  kBaseLinearVelocity,   // v_B [m/s] (3), privileged: a real robot estimates it
  kBaseAngularVelocity,  // gyro w_B [rad/s] (3)
  kProjectedGravity,     // gravity direction in B (3): the IMU's roll and pitch
  kBaseOrientation,      // full IMU attitude R_WB as w, x, y, z (4): yaw drifts on a real robot
  kVelocityCommand,      // vx [m/s], vy [m/s], yaw rate [rad/s] (3)
  kJointPositions,       // q [rad]; as a network input q − q_default (njoint)
  kJointVelocities,      // q̇ [rad/s] (njoint)
  kLastAction,           // the policy's previous action (njoint)
  kHeightScan,           // base height above the terrain at 187 points around it [m], privileged
  kGaitClock,            // the commanded gait's clock (policies/gait_clock.h); as a network input sin(2π t′_leg) for
                         // FL, FR, RL, RR, then cos(2π t′_leg) (8)
  kGaitParameters,       // the commanded gait; as a network input frequency [Hz], stance ratio, body height [m],
                         // swing height [m] (4)
  kFootContacts,         // contact flags FL, FR, RL, RR (4): privileged on robots without foot sensors (Ask1)
  kTerrainMap,           // the terrain's height anywhere near the base (policies/terrain_query.h), privileged; a query
                         // for built-in controllers, not a network input (size 0, rejected in policy.json)
};

// The policy.json name of a term ("base_linear_velocity", ...), and the inverse (nullopt when unknown).
const char* ObsTermName(ObsTerm term);
std::optional<ObsTerm> ObsTermFromName(const std::string& name);
// All catalogue names, for error messages and docs.
std::vector<std::string> ObsTermNames();
// Values one frame of the term has as a network input.
int ObsTermSize(ObsTerm term, int num_joints, int height_scan_size);
// False for a term a network cannot read (kTerrainMap).
bool IsNetworkInput(ObsTerm term);
// Only a simulator has it (results say so: a policy that reads one is "privileged").
bool IsPrivileged(ObsTerm term);
// A policy that reads the commanded gait follows its clock, and is scored against it (contact_schedule_agreement).
bool FollowsCommandedGait(const std::vector<ObsTerm>& terms);

}  // namespace locobench::policies
