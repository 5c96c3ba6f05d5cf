// terrains/ never sees Bullet, and OpenCV only in the PNG export (design.md: rooms and what they may use). Also the
// public sim header of the ground stays Bullet-free, since bench/ includes it without Bullet's include paths.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

namespace {

namespace fs = std::filesystem;

std::string Read(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

const std::regex kBulletInclude(R"(#\s*include\s*[<"](bt|Bullet|LinearMath)[^>"]*[>"])");
const std::regex kOpenCvInclude(R"(#\s*include\s*[<"]opencv2/)");

TEST(RoomBoundaries, TerrainsUseNoBulletAndOpenCvOnlyForPng) {
  const fs::path dir = fs::path(LOCOBENCH_SOURCE_DIR) / "terrains";
  int files = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    const auto ext = entry.path().extension();
    if (ext != ".h" && ext != ".cc") continue;
    ++files;
    const std::string text = Read(entry.path());
    EXPECT_FALSE(std::regex_search(text, kBulletInclude)) << entry.path();
    if (entry.path().filename() != "png_export.cc") {
      EXPECT_FALSE(std::regex_search(text, kOpenCvInclude)) << entry.path();
    }
  }
  EXPECT_GT(files, 10);
}

TEST(RoomBoundaries, PublicGroundHeaderHasNoBullet) {
  const fs::path header = fs::path(LOCOBENCH_SOURCE_DIR) / "sim" / "heightfield_ground.h";
  ASSERT_TRUE(fs::exists(header));
  EXPECT_FALSE(std::regex_search(Read(header), kBulletInclude));
}

}  // namespace
