// PNG picture of a heightfield: top view (x to the right, y up), heights through a colour map, a colour bar with
// height labels and a length scale bar. OpenCV stays inside png_export.cc.
#pragma once

#include <string>

#include "terrains/heightfield.h"

namespace locobench::terrains {

struct PngOptions {
  std::string title;           // drawn above the map (e.g. "pyramid_stairs_up d=0.5 seed=1")
  int min_map_pixels = 600;    // small fields are scaled up (nearest) so the longer side has at least this many
  int max_map_pixels = 2400;   // large fields are scaled down (area average) to at most this many
};

// The PNG file's bytes (the caller writes them: outputs are written atomically above this room).
std::string EncodeHeightfieldPng(const Heightfield& heightfield, const PngOptions& options = {});

}  // namespace locobench::terrains
