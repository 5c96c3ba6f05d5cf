#include "policies/observation_terms.h"

#include <algorithm>

namespace locobench::policies {
namespace {

struct TermInfo {
  ObsTerm term;
  const char* name;
  bool privileged;
};
constexpr TermInfo kTerms[] = {
    {ObsTerm::kBaseLinearVelocity, "base_linear_velocity", true},
    {ObsTerm::kBaseAngularVelocity, "base_angular_velocity", false},
    {ObsTerm::kProjectedGravity, "projected_gravity", false},
    {ObsTerm::kBaseOrientation, "base_orientation", false},
    {ObsTerm::kVelocityCommand, "velocity_command", false},
    {ObsTerm::kJointPositions, "joint_positions", false},
    {ObsTerm::kJointVelocities, "joint_velocities", false},
    {ObsTerm::kLastAction, "last_action", false},
    {ObsTerm::kHeightScan, "height_scan", true},
    {ObsTerm::kGaitClock, "gait_clock", false},
    {ObsTerm::kGaitParameters, "gait_parameters", false},
    {ObsTerm::kFootContacts, "foot_contacts", true},
    {ObsTerm::kTerrainMap, "terrain_map", true},
};

const TermInfo& Info(ObsTerm term) {
  return *std::find_if(std::begin(kTerms), std::end(kTerms), [term](const TermInfo& t) { return t.term == term; });
}

}  // namespace

const char* ObsTermName(ObsTerm term) { return Info(term).name; }

std::optional<ObsTerm> ObsTermFromName(const std::string& name) {
  for (const TermInfo& info : kTerms) {
    if (name == info.name) return info.term;
  }
  return std::nullopt;
}

std::vector<std::string> ObsTermNames() {
  std::vector<std::string> names;
  for (const TermInfo& info : kTerms) names.emplace_back(info.name);
  return names;
}

int ObsTermSize(ObsTerm term, int num_joints, int height_scan_size) {
  switch (term) {
    case ObsTerm::kBaseLinearVelocity:
    case ObsTerm::kBaseAngularVelocity:
    case ObsTerm::kProjectedGravity:
    case ObsTerm::kVelocityCommand:
      return 3;
    case ObsTerm::kBaseOrientation:
      return 4;
    case ObsTerm::kJointPositions:
    case ObsTerm::kJointVelocities:
    case ObsTerm::kLastAction:
      return num_joints;
    case ObsTerm::kHeightScan:
      return height_scan_size;
    case ObsTerm::kGaitClock:
      return 8;
    case ObsTerm::kGaitParameters:
    case ObsTerm::kFootContacts:
      return 4;
    case ObsTerm::kTerrainMap:
      return 0;
  }
  return 0;
}

bool IsNetworkInput(ObsTerm term) { return term != ObsTerm::kTerrainMap; }

bool IsPrivileged(ObsTerm term) { return Info(term).privileged; }

bool FollowsCommandedGait(const std::vector<ObsTerm>& terms) {
  return std::any_of(terms.begin(), terms.end(),
                     [](ObsTerm t) { return t == ObsTerm::kGaitClock || t == ObsTerm::kGaitParameters; });
}

}  // namespace locobench::policies
