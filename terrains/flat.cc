#include "terrains/flat.h"

namespace locobench::terrains {

Heightfield MakeFlat(const FlatParams& /*params*/, const TileGeometry& geometry) {
  return TileGridBuilder(geometry).Build();
}

}  // namespace locobench::terrains
