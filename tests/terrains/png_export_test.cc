#include "terrains/png_export.h"

#include <gtest/gtest.h>

#include "terrains/terrain_registry.h"

namespace locobench::terrains {
namespace {

TEST(PngExport, EncodesAPng) {
  const std::string png = EncodeHeightfieldPng(MakeTerrain({"pyramid_stairs_up", 0.5, {}, 0, 0, 0, ""}, 0), {"d=0.5"});
  ASSERT_GT(png.size(), 5000u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
}

}  // namespace
}  // namespace locobench::terrains
