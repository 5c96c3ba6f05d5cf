#include "terrains/terrain_registry.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <nlohmann/json.hpp>

#include "common/error.h"
#include "common/json_fields.h"
#include "terrains/discrete_obstacles.h"
#include "terrains/flat.h"
#include "terrains/gaps.h"
#include "terrains/pits.h"
#include "terrains/random_uniform.h"
#include "terrains/slopes.h"
#include "terrains/stairs.h"
#include "terrains/stepping_stones.h"
#include "terrains/waves.h"

namespace locobench::terrains {

namespace {

// One registered type: its description plus a type-erased "resolve, then optionally generate".
struct Entry {
  TerrainTypeInfo info;
  std::function<std::optional<Heightfield>(const TerrainSpec&, std::uint64_t, bool, ResolvedTerrain*)> run;
};

std::string Join(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& name : names) out += (out.empty() ? "" : ", ") + name;
  return out;
}

void CheckRange(const ParamField& field, double value, const std::string& field_name) {
  if (!std::isfinite(value)) throw InputError("", field_name, "must be a finite number");
  const bool below = field.min_exclusive ? value <= field.min : value < field.min;
  if (below || value > field.max) {
    throw InputError("", field_name,
                     "must be in " + std::string(field.min_exclusive ? "(" : "[") + FormatNumber(field.min) + ", " +
                         FormatNumber(field.max) + "], got " + FormatNumber(value));
  }
}

// Samples per tile at most: 2^24 (a 409.6 m square at 0.1 m; 40.96 m at 0.01 m). A sample costs about 15 bytes (a
// tile of 16.7·10⁶ took 255 MB more in `locobench terrain`, docs/terrains.md; one of 1.6·10⁹ took 23 GB and was
// killed), so this caps a tile near 250 MB; the runner keeps a few alive at once.
constexpr double kMaxTileSamples = 16777216.0;
// Heights rounded to less than 0.1 mm are not rounded at all in float64 at tile scale (1e-300 gave flat ground).
constexpr double kMinVerticalQuantumM = 1e-4;

// round(L/cell) + 1 by round(W/cell) + 1 (TileGridBuilder), in double so that nothing overflows before the check.
double TileSamples(const TileGeometry& g) {
  const auto side = [&](double extent_m) { return std::max(2.0, std::round(extent_m / g.cell_size_m) + 1.0); };
  return side(g.length_m) * side(g.width_m);
}

// Geometry from the spec's size fields (0 = default), checked.
TileGeometry ResolveGeometry(const TerrainSpec& spec, TileGeometry g) {
  const std::pair<const char*, double> sizes[] = {
      {"length_m", spec.length_m}, {"width_m", spec.width_m}, {"cell_size_m", spec.cell_size_m}};
  double* targets[] = {&g.length_m, &g.width_m, &g.cell_size_m};
  for (int i = 0; i < 3; ++i) {
    const auto& [name, value] = sizes[i];
    if (!std::isfinite(value) || value < 0.0)
      throw InputError("", name, "must be positive (or 0 for the type's default), got " + FormatNumber(value));
    if (value > 0.0) *targets[i] = value;
  }
  return g;
}

// The ground a spec asks for, checked against the type.
std::string ResolveGround(const TerrainSpec& spec, bool stepped) {
  if (spec.ground.empty()) return stepped ? "exact" : "heightfield";
  if (spec.ground != "exact" && spec.ground != "heightfield")
    throw InputError("", "ground", "must be \"exact\" or \"heightfield\", got \"" + spec.ground + "\"");
  if (spec.ground == "exact" && !stepped)
    throw InputError("", "ground",
                     "terrain type '" + spec.type + "' has no exact geometry (only stepped types have: stairs, " +
                         "obstacles, stepping stones, gaps, pits); use \"heightfield\"");
  return spec.ground;
}

enum Kind { kRadial = 0, kDirectional = 1, kStepped = 2 };

template <class Params, class Make>
Entry MakeEntry(std::string name, std::string summary, TileGeometry default_geometry, int kind, Make make) {
  const bool directional = (kind & kDirectional) != 0;
  const bool stepped = (kind & kStepped) != 0;
  Entry entry;
  entry.info.name = name;
  entry.info.summary = std::move(summary);
  entry.info.default_geometry = default_geometry;
  entry.info.directional = directional;
  entry.info.stepped = stepped;
  Params defaults = Params::FromDifficulty(0.0);
  for (const ParamField& field : defaults.Fields()) {
    entry.info.param_names.push_back(field.name);
    entry.info.param_docs.push_back(field.doc);
  }
  entry.run = [name, default_geometry, directional, stepped, make](const TerrainSpec& spec, std::uint64_t seed,
                                                                   bool generate, ResolvedTerrain* out) {
    if (!std::isfinite(spec.difficulty) || spec.difficulty < 0.0 || spec.difficulty > 1.0)
      throw InputError("", "difficulty", "must be in [0, 1], got " + FormatNumber(spec.difficulty));
    const std::string ground = ResolveGround(spec, stepped);
    Params params = Params::FromDifficulty(spec.difficulty);
    TileGeometry geometry = ResolveGeometry(spec, default_geometry);
    std::vector<ParamField> fields = params.Fields();
    std::vector<ParamField> settable = fields;  // the type's own parameters, then the geometry
    for (const ParamField& field : GeometryFields(geometry)) {
      CheckRange(field, *field.value, field.name);
      settable.push_back(field);
    }
    for (const auto& [key, value] : spec.params) {
      const std::string& param = key;  // clang 14 cannot capture a structured binding
      const auto target = std::find_if(settable.begin(), settable.end(),
                                       [&param](const ParamField& field) { return field.name == param; });
      if (target == settable.end()) {
        std::vector<std::string> known;
        for (const ParamField& field : settable) known.push_back(field.name);
        throw InputError("", "params." + key, "unknown parameter of terrain type '" + name + "' (known: " +
                                                   Join(known) + ")");
      }
      CheckRange(*target, value, "params." + key);
      *target->value = value;
    }
    // What depends on another parameter, checked once all are set (a parameter from the difficulty is left alone:
    // the shipped maps stay valid at every difficulty on their default geometry).
    for (const auto& [key, value] : spec.params) {
      const std::string& param = key;
      const auto target = std::find_if(settable.begin(), settable.end(),
                                       [&param](const ParamField& field) { return field.name == param; });
      if (target->at_least_one_cell && value < geometry.cell_size_m) {
        throw InputError("", "params." + key,
                         "must be at least one cell (cell_size_m " + FormatNumber(geometry.cell_size_m) + " m), got " +
                             FormatNumber(value));
      }
    }
    for (const auto& [name, value] :
         {std::pair{"length_m", geometry.length_m}, std::pair{"width_m", geometry.width_m}}) {
      if (value < geometry.cell_size_m) {
        throw InputError("", name,
                         "must be at least one cell (cell_size_m " + FormatNumber(geometry.cell_size_m) + " m), got " +
                             FormatNumber(value));
      }
    }
    if (geometry.vertical_quantum_m > 0.0 && geometry.vertical_quantum_m < kMinVerticalQuantumM) {
      throw InputError("", spec.params.count("vertical_quantum_m") ? "params.vertical_quantum_m" : "vertical_quantum_m",
                       "must be 0 (no rounding) or at least " + FormatNumber(kMinVerticalQuantumM) + " m, got " +
                           FormatNumber(geometry.vertical_quantum_m));
    }
    if (const double samples = TileSamples(geometry); samples > kMaxTileSamples) {
      const bool cell_set = spec.cell_size_m > 0.0 || spec.params.count("cell_size_m");
      throw InputError("", cell_set ? (spec.cell_size_m > 0.0 ? "cell_size_m" : "params.cell_size_m") : "length_m",
                       FormatNumber(geometry.length_m) + " × " + FormatNumber(geometry.width_m) + " m at " +
                           FormatNumber(geometry.cell_size_m) + " m cells is " + FormatNumber(samples) +
                           " height samples; the limit is " + FormatNumber(kMaxTileSamples) +
                           " (about 250 MB): use larger cells or a smaller tile");
    }
    if (out != nullptr) {
      out->type = name;
      out->difficulty = spec.difficulty;
      out->geometry = geometry;
      out->ground = ground;
      out->params.clear();
      for (const ParamField& field : fields) out->params.emplace_back(field.name, *field.value);
      out->goal_yaw_rad = directional ? std::optional<double>(0.0) : std::nullopt;
      if (name == "stairs_straight") {
        auto param = [&](const std::string& key) {
          for (const auto& [field, value] : out->params) {
            if (field == key) return value;
          }
          LOCO_DEMAND(false, "stairs_straight has no parameter " + key);
          return 0.0;
        };
        out->goal_distance_m = param("start_m") + param("num_steps") * param("tread_m") + 0.5;
      }
    }
    if (!generate) return std::optional<Heightfield>();
    Heightfield terrain = make(params, geometry, seed);
    if (ground == "heightfield" && terrain.steps() != nullptr) return std::optional<Heightfield>(terrain.WithoutSteps());
    return std::optional<Heightfield>(std::move(terrain));
  };
  return entry;
}

const std::vector<Entry>& Entries() {
  static const std::vector<Entry> entries = [] {
    const TileGeometry standard;  // 8 × 8 m, 0.1 m cells, 0.005 m quantum: legged_gym
    TileGeometry stairs = standard;
    stairs.cell_size_m = kStairsCellSize_m;
    // Types used for straight-line walking tests get a long runway along x: 12 m ahead of the centre spawn (and
    // 12 m behind, for backward commands). Suites that need more set length_m.
    TileGeometry runway = standard;
    runway.length_m = 24.0;
    TileGeometry straight = stairs;
    straight.length_m = 24.0;
    std::vector<Entry> e;
    e.push_back(MakeEntry<FlatParams>("flat", "flat ground at z = 0", runway, kRadial,
                                      [](const FlatParams& p, const TileGeometry& g, std::uint64_t) {
                                        return MakeFlat(p, g);
                                      }));
    e.push_back(MakeEntry<RandomUniformParams>(
        "random_uniform", "uniform random heights on a 0.2 m grid, interpolated", runway, kRadial,
        [](const RandomUniformParams& p, const TileGeometry& g, std::uint64_t s) { return MakeRandomUniform(p, g, s); }));
    e.push_back(MakeEntry<SlopeParams>("pyramid_slope_up", "pyramid slope, centre at the bottom: walking out climbs",
                                       standard, kRadial, [](const SlopeParams& p, const TileGeometry& g, std::uint64_t) {
                                         return MakePyramidSlope(p, Climb::kUp, g);
                                       }));
    e.push_back(MakeEntry<SlopeParams>("pyramid_slope_down", "pyramid slope, centre on top: walking out descends",
                                       standard, kRadial, [](const SlopeParams& p, const TileGeometry& g, std::uint64_t) {
                                         return MakePyramidSlope(p, Climb::kDown, g);
                                       }));
    e.push_back(MakeEntry<RoughSlopeParams>(
        "rough_slope", "pyramid slope (centre on top) plus ±0.05 m uniform noise", standard, kRadial,
        [](const RoughSlopeParams& p, const TileGeometry& g, std::uint64_t s) { return MakeRoughSlope(p, g, s); }));
    e.push_back(MakeEntry<StairsParams>("pyramid_stairs_up", "pyramid stairs, centre at the bottom: walking out climbs",
                                        stairs, kStepped, [](const StairsParams& p, const TileGeometry& g, std::uint64_t) {
                                          return MakePyramidStairs(p, Climb::kUp, g);
                                        }));
    e.push_back(MakeEntry<StairsParams>("pyramid_stairs_down", "pyramid stairs, centre on top: walking out descends",
                                        stairs, kStepped, [](const StairsParams& p, const TileGeometry& g, std::uint64_t) {
                                          return MakePyramidStairs(p, Climb::kDown, g);
                                        }));
    e.push_back(MakeEntry<StraightStairsParams>(
        "stairs_straight", "a flight up, a landing and a flight down along +x, starting 1 m ahead of the spawn",
        straight, kDirectional | kStepped,
        [](const StraightStairsParams& p, const TileGeometry& g, std::uint64_t) { return MakeStraightStairs(p, g); }));
    e.push_back(MakeEntry<DiscreteObstaclesParams>(
        "discrete_obstacles", "20 raised or lowered rectangles of 1-2 m around a 3 m platform", standard, kStepped,
        [](const DiscreteObstaclesParams& p, const TileGeometry& g, std::uint64_t s) {
          return MakeDiscreteObstacles(p, g, s);
        }));
    e.push_back(MakeEntry<SteppingStonesParams>(
        "stepping_stones", "rows of square stones over 10 m holes around a 4 m platform", standard, kStepped,
        [](const SteppingStonesParams& p, const TileGeometry& g, std::uint64_t s) {
          return MakeSteppingStones(p, g, s);
        }));
    e.push_back(MakeEntry<GapParams>("gaps", "a square ring 5 m deep around a 3 m platform", standard, kStepped,
                                     [](const GapParams& p, const TileGeometry& g, std::uint64_t) {
                                       return MakeGap(p, g);
                                     }));
    e.push_back(MakeEntry<PitParams>("pits", "the central 4 m square lowered", standard, kStepped,
                                     [](const PitParams& p, const TileGeometry& g, std::uint64_t) {
                                       return MakePit(p, g);
                                     }));
    e.push_back(MakeEntry<WavesParams>("waves", "two crossed cosine waves, crest at the centre", standard, kRadial,
                                       [](const WavesParams& p, const TileGeometry& g, std::uint64_t) {
                                         return MakeWaves(p, g);
                                       }));
    return e;
  }();
  return entries;
}

const Entry& FindEntry(const std::string& name) {
  for (const Entry& entry : Entries())
    if (entry.info.name == name) return entry;
  throw InputError("", "type", "unknown terrain type '" + name + "' (known: " + Join(TerrainTypeNames()) + ")");
}

}  // namespace

const std::vector<TerrainTypeInfo>& TerrainTypes() {
  static const std::vector<TerrainTypeInfo> infos = [] {
    std::vector<TerrainTypeInfo> out;
    for (const Entry& entry : Entries()) out.push_back(entry.info);
    return out;
  }();
  return infos;
}

std::vector<std::string> TerrainTypeNames() {
  std::vector<std::string> names;
  for (const Entry& entry : Entries()) names.push_back(entry.info.name);
  return names;
}

const TerrainTypeInfo& FindTerrainType(const std::string& name) { return FindEntry(name).info; }

ResolvedTerrain ResolveTerrain(const TerrainSpec& spec) {
  ResolvedTerrain resolved;
  FindEntry(spec.type).run(spec, 0, false, &resolved);
  return resolved;
}

Heightfield MakeTerrain(const TerrainSpec& spec, std::uint64_t seed) {
  return *FindEntry(spec.type).run(spec, seed, true, nullptr);
}

namespace {


}  // namespace

TerrainSpec ParseTerrainSpec(const nlohmann::json& j, const std::string& file, const std::string& field) {
  const std::string prefix = field.empty() ? "" : field + ".";
  // schema_version is tolerated: a terrain file of its own may carry one.
  const JsonFields f(j, file, field, {"type", "difficulty", "length_m", "width_m", "cell_size_m", "params",
                                      "ground", "schema_version"});
  TerrainSpec spec;
  if (!f.Has("type") || !f.At("type").is_string()) {
    f.Fail("type", "required string (one of " + Join(TerrainTypeNames()) + ")");
  }
  spec.type = f.At("type").get<std::string>();
  if (const auto v = f.Optional("difficulty")) spec.difficulty = v->Number();
  if (const auto v = f.Optional("length_m")) spec.length_m = v->Number();
  if (const auto v = f.Optional("width_m")) spec.width_m = v->Number();
  if (const auto v = f.Optional("cell_size_m")) spec.cell_size_m = v->Number();
  if (const auto v = f.Optional("params")) {
    const JsonFields params(v->json(), file, v->path());
    for (const auto& [name, number] : params.object().items()) spec.params[name] = params.Required(name).Number();
  }
  // Checked against the type by ResolveTerrain below.
  if (const auto v = f.Optional("ground")) spec.ground = v->String();
  // Check everything now, so that a suite fails when it is read rather than in the middle of a run.
  try {
    ResolveTerrain(spec);
  } catch (const InputError& error) {
    throw InputError(file, prefix + error.field(), error.message());  // re-issued with the file and the prefix
  }
  return spec;
}

nlohmann::json TerrainSpecToJson(const TerrainSpec& spec) {
  nlohmann::json j = {{"type", spec.type}, {"difficulty", spec.difficulty}};
  if (!spec.params.empty()) j["params"] = spec.params;
  if (spec.length_m > 0) j["length_m"] = spec.length_m;
  if (spec.width_m > 0) j["width_m"] = spec.width_m;
  if (spec.cell_size_m > 0) j["cell_size_m"] = spec.cell_size_m;
  if (!spec.ground.empty()) j["ground"] = spec.ground;
  return j;
}

nlohmann::json ResolvedTerrainToJson(const ResolvedTerrain& r) {
  nlohmann::json params = nlohmann::json::object();
  for (const auto& [name, value] : r.params) params[name] = value;
  nlohmann::json j = {{"type", r.type},
                      {"difficulty", r.difficulty},
                      {"length_m", r.geometry.length_m},
                      {"width_m", r.geometry.width_m},
                      {"cell_size_m", r.geometry.cell_size_m},
                      {"vertical_quantum_m", r.geometry.vertical_quantum_m},
                      {"ground", r.ground},
                      {"params", params}};
  if (r.goal_yaw_rad) j["goal_yaw_rad"] = *r.goal_yaw_rad;
  if (r.goal_distance_m) j["goal_distance_m"] = *r.goal_distance_m;
  return j;
}

}  // namespace locobench::terrains
