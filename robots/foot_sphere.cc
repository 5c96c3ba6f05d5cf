#include "robots/foot_sphere.h"

namespace locobench::robots {

double FootSphereRadius(const RobotModel& model, int foot) {
  const Frame& frame = model.frames()[static_cast<size_t>(model.foot_frame(foot))];
  for (const Geometry& g : model.links()[static_cast<size_t>(frame.link)].collisions) {
    if (g.kind == Geometry::Kind::kSphere && (g.X_LG.translation() - frame.X_LF.translation()).norm() < 1e-6) {
      return g.radius_m;
    }
  }
  return 0.0;
}

}  // namespace locobench::robots
