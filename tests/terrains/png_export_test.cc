#include "terrains/png_export.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "common/error.h"
#include "terrains/terrain_registry.h"
#include "tests/temp_dir.h"

namespace locobench::terrains {
namespace {

TEST(PngExport, WritesAPng) {
  const auto path = locobench::testing::UniqueTempDir("png-export") / "stairs.png";
  WriteHeightfieldPng(MakeTerrain({"pyramid_stairs_up", 0.5, {}, 0, 0, 0, ""}, 0), path.string(), {"stairs d=0.5"});
  ASSERT_TRUE(std::filesystem::exists(path));
  std::ifstream in(path, std::ios::binary);
  char magic[4] = {};
  in.read(magic, 4);
  EXPECT_EQ(std::string(magic + 1, 3), "PNG");
  EXPECT_GT(std::filesystem::file_size(path), 5000u);
  std::filesystem::remove(path);
}

TEST(PngExport, UnwritablePathIsAnInputErrorNamingTheFile) {
  const std::string path = "/nonexistent-dir/x.png";
  try {
    WriteHeightfieldPng(MakeTerrain({"flat", 0, {}, 0, 0, 0, ""}, 0), path);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path);
  }
}

}  // namespace
}  // namespace locobench::terrains
