// The terrain types by name (as on the command line and in suites), their parameters, and MakeTerrain: the one entry
// point from a TerrainSpec {type, difficulty, overrides, size} to a Heightfield.
//
// Resolution order: the type's defaults → its difficulty mapping → the overrides by name. Every override is checked
// against the parameter's range, and every error names the field: `difficulty: must be in [0, 1], got 1.5`,
// `params.step_height_m: must be >= 0, got -0.1`, `type: unknown terrain type 'stairz' (known: ...)`.
#pragma once

#include <cstdint>
#include <map>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "common/json_fields.h"  // FormatNumber, for messages and tile names
#include "terrains/heightfield.h"
#include "terrains/tile_geometry.h"

namespace locobench::terrains {

struct TerrainSpec {
  std::string type;                       // one of TerrainTypeNames()
  double difficulty = 0.0;                // [0, 1]
  std::map<std::string, double> params;   // physical parameters set directly, e.g. {"step_height_m": 0.18}
  // Tile size; 0 takes the type's default (see TerrainTypeInfo::default_geometry).
  double length_m = 0.0;
  double width_m = 0.0;
  double cell_size_m = 0.0;
  // The ground of a stepped type: "exact" (its StepGeometry: vertical risers, flat treads) or "heightfield" (the
  // sampled grid, risers as one-cell ramps). Empty: exact where the type has it, else heightfield.
  std::string ground;
};

struct TerrainTypeInfo {
  std::string name;
  std::string summary;
  TileGeometry default_geometry;
  bool directional = false;  // has a goal direction (+x); the others are radially symmetric about the spawn
  bool stepped = false;      // piecewise flat: has exact geometry (Heightfield::steps)
  // Names of the type's own parameters (geometry fields come on top: length_m, width_m, cell_size_m,
  // vertical_quantum_m).
  std::vector<std::string> param_names;
  std::vector<std::string> param_docs;
};

// In the order of the issue: flat, random_uniform, pyramid_slope_up, ...
const std::vector<TerrainTypeInfo>& TerrainTypes();
std::vector<std::string> TerrainTypeNames();
// Throws InputError(field "type") for an unknown name.
const TerrainTypeInfo& FindTerrainType(const std::string& name);

// A spec with every parameter resolved: what a report records.
struct ResolvedTerrain {
  std::string type;
  double difficulty = 0.0;
  TileGeometry geometry;
  std::string ground;                                  // "exact" or "heightfield"
  std::vector<std::pair<std::string, double>> params;  // the type's parameters, in declaration order
  std::optional<double> goal_yaw_rad;                  // set for directional types
  // Directional types: how far along the goal heading the base must get for the episode to count as having crossed
  // the obstacle (stairs_straight: 0.5 m past the top riser, onto the landing) [m].
  std::optional<double> goal_distance_m;
};

// Checks and resolves a spec without generating anything. Throws InputError naming the field.
ResolvedTerrain ResolveTerrain(const TerrainSpec& spec);

// Generates the terrain: a tile centred on the world origin, where robots spawn. Pure: the same (spec, seed) gives a
// byte-identical heightfield (and exact geometry, for stepped types with ground "exact"). Throws InputError for bad
// specs.
Heightfield MakeTerrain(const TerrainSpec& spec, std::uint64_t seed);

// JSON form: {"type": "pyramid_stairs_up", "difficulty": 0.5, "params": {"step_height_m": 0.18},
//             "length_m": 8, "width_m": 8, "cell_size_m": 0.02, "ground": "exact"}; only "type" is required. Unknown keys are errors
// (a misspelt "dificulty" would otherwise silently give difficulty 0). Errors read `file: field.sub: message`
// with field the given prefix (e.g. "terrains[2]").
TerrainSpec ParseTerrainSpec(const nlohmann::json& j, const std::string& file, const std::string& field);
nlohmann::json TerrainSpecToJson(const TerrainSpec& spec);
nlohmann::json ResolvedTerrainToJson(const ResolvedTerrain& resolved);

}  // namespace locobench::terrains
