// The faces of a StepGeometry, as sim/ needs them to build Bullet ground: flat tops merged into rectangles and
// vertical risers between neighbouring cells of different height, merged along their edge line. Together they are
// the whole exposed surface inside the tile (no faces between cells of one height, none on the tile's border).
#pragma once

#include <vector>

#include "terrains/step_geometry.h"

namespace locobench::terrains {

// A flat rectangle [x0, x1] × [y0, y1] at height z [m].
struct StepTop {
  double x0_m, x1_m, y0_m, y1_m, z_m;
};

// A vertical face on the plane x = at_m (along_x false: spanning y) or y = at_m (along_x true: spanning x), from
// `from_m` to `to_m` along it and from z_low_m to z_high_m; its outward normal points to the lower side:
// −axis when the cells before the plane are lower (`lower_before`), +axis otherwise.
struct StepRiser {
  bool along_x;
  double at_m, from_m, to_m, z_low_m, z_high_m;
  bool lower_before;
};

// Rectangles: runs of equal height along x in each row of cells, joined with identical runs of the next rows.
std::vector<StepTop> StepTops(const StepGeometry& steps);
std::vector<StepRiser> StepRisers(const StepGeometry& steps);

}  // namespace locobench::terrains
