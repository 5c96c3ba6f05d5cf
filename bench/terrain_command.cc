#include "bench/terrain_command.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bench/command.h"
#include "common/error.h"
#include "common/output_file.h"
#include "terrains/png_export.h"
#include "terrains/terrain_registry.h"
#include "terrains/terrain_stats.h"
#include "terrains/tile_grid.h"

namespace locobench::bench {
namespace {

using nlohmann::json;

struct TerrainArgs {
  std::string type;
  double difficulty = 0.0;
  std::uint64_t seed = 0;
  double length_m = 0.0;
  double width_m = 0.0;
  double cell_size_m = 0.0;
  std::string ground;               // "", "exact", "heightfield"
  std::vector<std::string> params;  // NAME=VALUE
  std::string png_path;
  std::string json_path;            // "-": stdout
  bool list = false;
};

// Command-line names of the spec's fields, so that errors point at the flag the user typed.
std::string FlagOf(const std::string& field) {
  if (field == "type") return "--type";
  if (field == "difficulty") return "--difficulty";
  if (field == "length_m") return "--length";
  if (field == "width_m") return "--width";
  if (field == "cell_size_m") return "--cell";
  if (field == "ground") return "--ground";
  if (field.rfind("params.", 0) == 0) return "--param " + field.substr(7);
  return field;
}

terrains::TerrainSpec SpecFromArgs(const TerrainArgs& args) {
  terrains::TerrainSpec spec;
  spec.type = args.type;
  spec.difficulty = args.difficulty;
  spec.length_m = args.length_m;
  spec.width_m = args.width_m;
  spec.cell_size_m = args.cell_size_m;
  spec.ground = args.ground;
  for (const std::string& item : args.params) {
    const std::size_t eq = item.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == item.size())
      throw InputError("", "--param", "expects NAME=VALUE (e.g. step_height_m=0.18), got '" + item + "'");
    const std::string name = item.substr(0, eq);
    const std::string text = item.substr(eq + 1);
    const double value = ParseWholeNumber(text);
    if (std::isnan(value)) throw InputError("", "--param " + name, "expects a number, got '" + text + "'");
    spec.params[name] = value;
  }
  return spec;
}

void PrintTypes() {
  for (const auto& info : terrains::TerrainTypes()) {
    const auto& g = info.default_geometry;
    std::printf("%-20s %s\n%20s default tile %g x %g m, cell %g m%s%s\n", info.name.c_str(), info.summary.c_str(), "",
                g.length_m, g.width_m, g.cell_size_m, info.directional ? ", directional (+x)" : "",
                info.stepped ? ", exact ground" : "");
    for (std::size_t i = 0; i < info.param_names.size(); ++i)
      std::printf("%20s   %-20s %s\n", "", info.param_names[i].c_str(), info.param_docs[i].c_str());
  }
  std::printf("\nevery type also takes length_m, width_m, cell_size_m and vertical_quantum_m as --param\n");
}

void Run(const TerrainArgs& args) {
  if (args.list) {
    PrintTypes();
    return;
  }
  if (args.type.empty()) throw InputError("", "--type", "required (see --list for the types)");
  const terrains::TerrainSpec spec = SpecFromArgs(args);
  terrains::ResolvedTerrain resolved;
  std::unique_ptr<terrains::Heightfield> hf;
  try {
    resolved = terrains::ResolveTerrain(spec);
    hf = std::make_unique<terrains::Heightfield>(terrains::MakeTerrain(spec, args.seed));
  } catch (const InputError& error) {
    throw InputError("", FlagOf(error.field()), error.message());
  }
  const terrains::TerrainStatistics stats = terrains::MeasureTerrain(*hf, resolved);
  const Eigen::Vector3d spawn = terrains::SpawnPoint(*hf, hf->centre_m());

  json record = {{"schema_version", 1},
                 {"terrain", terrains::ResolvedTerrainToJson(resolved)},
                 {"seed", args.seed},
                 {"nx", hf->nx()},
                 {"ny", hf->ny()},
                 {"size_m", {hf->size_m().x(), hf->size_m().y()}},
                 {"origin_m", {hf->origin_m().x(), hf->origin_m().y()}},
                 {"min_height_m", hf->min_height_m()},
                 {"max_height_m", hf->max_height_m()},
                 {"spawn_m", {spawn.x(), spawn.y(), spawn.z()}}};
  json statistics = json::object();
  for (const auto& s : stats) statistics[s.name] = s.value;
  record["statistics"] = statistics;

  if (!args.png_path.empty()) {
    char title[128];
    std::snprintf(title, sizeof(title), "%s  d=%g  seed=%llu", resolved.type.c_str(), resolved.difficulty,
                  static_cast<unsigned long long>(args.seed));
    WriteFileAtomically(args.png_path, terrains::EncodeHeightfieldPng(*hf, {title}));
  }
  if (args.json_path == "-") {
    std::cout << record.dump(2) << "\n";
    return;
  }
  if (!args.json_path.empty()) {
    WriteFileAtomically(args.json_path, record.dump(2) + "\n");
  }

  const auto& g = resolved.geometry;
  std::printf("terrain %s  difficulty %g  seed %llu\n", resolved.type.c_str(), resolved.difficulty,
              static_cast<unsigned long long>(args.seed));
  std::printf("  size %.3f x %.3f m, %d x %d samples, cell %g m, vertical quantum %g m\n", hf->size_m().x(),
              hf->size_m().y(), hf->nx(), hf->ny(), g.cell_size_m, g.vertical_quantum_m);
  std::printf("  height min %.4f m, max %.4f m\n", hf->min_height_m(), hf->max_height_m());
  if (hf->steps() != nullptr) {
    std::printf("  ground exact: %d x %d flat cells (vertical risers), HeightAt reads them\n", hf->steps()->nx(),
                hf->steps()->ny());
  } else {
    std::printf("  ground heightfield: the samples, linear between them\n");
  }
  std::printf("  spawn (%.3f, %.3f, %.4f) m, goal %s\n", spawn.x(), spawn.y(), spawn.z(),
              resolved.goal_yaw_rad ? "+x (yaw 0)" : "none (radial)");
  std::printf("  parameters:\n");
  for (const auto& [name, value] : resolved.params) std::printf("    %-22s %g\n", name.c_str(), value);
  std::printf("  measured:\n");
  for (const auto& s : stats) std::printf("    %-22s %.6g\n", s.name.c_str(), s.value);
  if (!args.png_path.empty()) std::printf("  wrote %s\n", args.png_path.c_str());
  if (!args.json_path.empty()) std::printf("  wrote %s\n", args.json_path.c_str());
}

}  // namespace

void AddTerrainCommand(CLI::App& root) {
  auto args = std::make_shared<TerrainArgs>();
  CLI::App* command = root.add_subcommand(
      "terrain",
      "Generate one terrain and print its statistics.\n"
      "Difficulty d in [0, 1] maps to physical parameters as legged_gym does (e.g. stairs: step 0.05 + 0.18 d); "
      "--param sets any of them directly. Robots spawn at the tile centre (the world origin).");
  command->add_option("--type", args->type, "terrain type (see --list)");
  command->add_option("--difficulty", args->difficulty, "difficulty in [0, 1] (default 0)");
  command->add_option("--seed", args->seed, "random seed (default 0); same seed, same terrain, byte for byte")
      ->check(SeedValue());
  command->add_option("--length", args->length_m, "tile length along x [m] (default: the type's, 8; flat and stairs_straight 24)");
  command->add_option("--width", args->width_m, "tile width along y [m] (default 8)");
  command->add_option("--cell", args->cell_size_m, "cell size [m] (default 0.1; stairs 0.02)");
  command->add_option("--ground", args->ground,
                      "stepped types: 'exact' (default: flat cells and vertical risers) or 'heightfield' (the samples)");
  command->add_option("--param", args->params,
                      "set a physical parameter directly, NAME=VALUE (repeatable), e.g. --param step_height_m=0.18");
  command->add_option("--png", args->png_path, "write a PNG picture (colour map, height and length scale bars)");
  command->add_option("--json", args->json_path,
                      "write the statistics as JSON to a file; '-' prints only the JSON to stdout");
  command->add_flag("--list", args->list, "list the terrain types and their parameters");
  command->callback([args] { Run(*args); });
}

}  // namespace locobench::bench
