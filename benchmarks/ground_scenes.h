// The scenes ground_benchmark (Bullet) and mujoco_benchmark (MuJoCo) both measure, so that their figures compare.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "terrains/terrain_registry.h"

namespace locobench::benchmarks {

struct Scene {
  const char* name;
  bool plane;              // a plane (what suites get for plain flat ground), no terrain
  terrains::TerrainSpec spec;
  double stand_x_m;        // where the standing robot's base is: on stepped scenes across a riser
};

inline terrains::TerrainSpec Spec(const char* type, double difficulty, std::map<std::string, double> params = {}) {
  terrains::TerrainSpec spec;
  spec.type = type;
  spec.difficulty = difficulty;
  spec.params = std::move(params);
  return spec;
}

// Stairs of 5 cm: both robots climb them with builtin:trot (docs/trot.md), so the trot compares one gait. The
// standing robot straddles the first riser (stairs_straight: x = 1 m; pyramid_stairs_up: the platform's edge at
// 4 − 8·0.31 = 1.52 m), rear feet below it, front feet on the tread above.
inline const std::vector<Scene>& Scenes() {
  static const std::vector<Scene> scenes = {
      {"plane", true, {}, 0.0},
      {"flat_0.1", false, Spec("flat", 0.0), 0.0},
      {"random_uniform_0.3", false, Spec("random_uniform", 0.3), 0.0},
      {"stairs_5cm", false, Spec("stairs_straight", 0.0, {{"step_height_m", 0.05}}), 1.0},
      {"stairs_8cm", false, Spec("stairs_straight", 0.0, {{"step_height_m", 0.08}}), 1.0},
      {"pyramid_up_5cm", false, Spec("pyramid_stairs_up", 0.0), 1.52},
  };
  return scenes;
}

inline std::unique_ptr<terrains::Heightfield> MakeScene(const Scene& scene, bool sampled) {
  if (scene.plane) return nullptr;
  terrains::Heightfield hf = terrains::MakeTerrain(scene.spec, 1);
  return std::make_unique<terrains::Heightfield>(sampled ? hf.WithoutSteps() : std::move(hf));
}

}  // namespace locobench::benchmarks
