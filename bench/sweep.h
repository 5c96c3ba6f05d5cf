// A suite's "sweeps" (docs/suites.md): one parameter at a time set to each of a list of values, every other setting
// as the suite has it — friction, added mass, motor strength, push strength, command speed, or any parameter of the
// suite's terrain types (a riser height without one terrain entry per value).
//
// Episodes of a sweep point differ from the suite's other episodes only in that parameter: they keep their episode
// seed (the same spawn, noise and push times along a sweep), and a terrain parameter changes the ground's geometry,
// not its random draws.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "episodes/episode_setup.h"
#include "reports/results_model.h"
#include "terrains/terrain_registry.h"

namespace locobench::bench {

struct Sweep {
  std::string parameter;
  std::vector<double> values;
};

// The parameters that are settings of the episode rather than of the terrain, with what each sets:
//   friction            ground friction (randomisation.friction becomes [v, v])
//   added_mass_kg       mass added to the base (randomisation.added_base_mass_kg becomes [v, v])
//   motor_strength      factor on every torque (randomisation.motor_strength becomes [v, v])
//   push_velocity_mps   push strength (randomisation.push.max_velocity_mps; the suite's push interval)
//   command_scale       factor on every command's velocities
bool IsEpisodeSweepParameter(const std::string& parameter);

// Reads the suite's "sweeps" array. `terrain_specs` are the suite's terrain entries (a terrain parameter must be one
// of every entry's type, and each value valid for it at every difficulty), `difficulties` theirs; `push_interval_s`
// the suite's (a push sweep needs pushes). Throws InputError(file, "sweeps[i]…", message).
std::vector<Sweep> ParseSweeps(const nlohmann::json& sweeps, const std::string& file,
                               const std::vector<terrains::TerrainSpec>& terrain_specs,
                               const std::vector<std::vector<double>>& difficulties, double push_interval_s);

// The largest command_scale of the sweeps (1 without one): how far the fastest sweep point carries the base.
double LargestCommandScale(const std::vector<Sweep>& sweeps);

// A sweep point applied: to a terrain spec (terrain parameters; others leave it alone) and to an episode's setup
// (episode parameters; terrain parameters leave it alone). Empty points change nothing.
void ApplySweepPoint(const reports::SweepPoint& point, terrains::TerrainSpec* terrain);
void ApplySweepPoint(const reports::SweepPoint& point, episodes::EpisodeSetup* setup);
// command_scale's effect on one schedule (the commands results.json records as run).
std::vector<CommandSegment> ScaledSegments(const reports::SweepPoint& point, std::vector<CommandSegment> segments);

}  // namespace locobench::bench
