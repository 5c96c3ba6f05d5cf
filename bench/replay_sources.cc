#include "bench/replay_sources.h"

#include <algorithm>
#include <map>
#include <memory>
#include <tuple>

#include "bench/runner.h"
#include "bench/suite.h"
#include "robots/robot_loader.h"

namespace locobench::bench {

reports::HeightGrid ToHeightGrid(const terrains::Heightfield& hf) {
  reports::HeightGrid grid;
  grid.nx = hf.nx();
  grid.ny = hf.ny();
  grid.cell_m = hf.cell_size_m();
  grid.origin_W = hf.origin_m() - Eigen::Vector2d::Constant(hf.cell_size_m() / 2.0);
  grid.heights_m = hf.heights_m();
  return grid;
}

reports::ReplaySources SuiteReplaySources(const reports::Results& results, const std::string& dir) {
  reports::ReplaySources sources;
  const std::string file = dir + "/results.json: context.suite";
  std::shared_ptr<const Suite> suite;
  try {
    nlohmann::json doc = results.context.suite;
    // A replay needs the robots, terrains, commands and seeds. Policy packages are left out: a path relative to the
    // suite file does not resolve from here, and no policy acts in a replay.
    doc["policies"] = nlohmann::json::array({"builtin:stand"});
    suite = std::make_shared<const Suite>(ParseSuite(doc, file));
  } catch (const std::exception& error) {
    sources.unavailable = "the suite recorded in results.json cannot be read back: " + std::string(error.what());
    return sources;
  }
  // Episodes by what picks their ground (the runner's terrain key) and robot; the policy does not matter.
  using Key = std::tuple<std::string, std::string, double, reports::SweepPoint, std::uint64_t, std::string>;
  auto specs = std::make_shared<std::map<Key, EpisodeSpec>>();
  for (const EpisodeSpec& spec : ExpandSuite(*suite)) {
    specs->emplace(Key{suite->robot_labels[spec.robot], suite->terrains[spec.terrain].label, spec.difficulty,
                       spec.sweep, spec.seed, suite->commands[spec.command].name},
                   spec);
  }
  // Rows name robots by label; the suite says where each is (a shipped name or a path, as the run loaded it).
  sources.robot = [suite, file](const std::string& label) {
    const auto it = std::find(suite->robot_labels.begin(), suite->robot_labels.end(), label);
    if (it == suite->robot_labels.end()) throw InputError(file, "robots", "has no robot named " + label);
    robots::LoadOptions options;
    options.load_visual_meshes = false;        // reports/replay_geometry.cc reads the visual meshes it draws
    options.warn = [](const std::string&) {};  // the run has printed them already
    const std::string& robot = suite->robots[static_cast<size_t>(it - suite->robot_labels.begin())];
    return std::make_shared<const robots::RobotModel>(robots::LoadRobot(robot, options));
  };
  // Each ground is made once per report, by the runner's key: every robot, policy and command of one terrain,
  // difficulty, terrain sweep point and seed walks on the same one.
  auto made = std::make_shared<std::map<TerrainKey, std::shared_ptr<const reports::HeightGrid>>>();
  sources.terrain = [suite, specs, made, file](const reports::EpisodeRow& row) {
    const auto it =
        specs->find(Key{row.robot, row.terrain_type, row.difficulty, row.sweep, row.seed, row.command.name});
    if (it == specs->end()) throw InputError(file, "", "has no episode like " + row.id);
    const EpisodeSpec& spec = it->second;
    auto& grid = (*made)[TerrainKeyOf(spec)];
    if (!grid) {
      const std::unique_ptr<terrains::Heightfield> terrain = MakeEpisodeTerrain(*suite, spec);
      if (!terrain) return std::shared_ptr<const reports::HeightGrid>();  // the flat plane
      grid = std::make_shared<const reports::HeightGrid>(ToHeightGrid(*terrain));
    }
    return grid;
  };
  return sources;
}

}  // namespace locobench::bench
