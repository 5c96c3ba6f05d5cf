// The replay data's encoding (reports/replay_data.h): RFC 4648 base64, little-endian float32 arrays that decode to
// the values written, and JSON that cannot end its <script> element.
#include "reports/replay_data.h"

#include <gtest/gtest.h>

#include <cstring>

namespace locobench::reports {
namespace {

std::string Base64Of(const std::string& s) { return Base64(s.data(), s.size()); }

std::vector<unsigned char> Unbase64(const std::string& text) {
  const std::string alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::vector<unsigned char> out;
  unsigned bits = 0, value = 0;
  for (char c : text) {
    if (c == '=') break;
    value = (value << 6) | static_cast<unsigned>(alphabet.find(c));
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out.push_back(static_cast<unsigned char>((value >> bits) & 0xFF));
    }
  }
  return out;
}

TEST(ReplayDataTest, Base64IsRfc4648) {  // the RFC's test vectors (section 10)
  EXPECT_EQ(Base64Of(""), "");
  EXPECT_EQ(Base64Of("f"), "Zg==");
  EXPECT_EQ(Base64Of("fo"), "Zm8=");
  EXPECT_EQ(Base64Of("foo"), "Zm9v");
  EXPECT_EQ(Base64Of("foob"), "Zm9vYg==");
  EXPECT_EQ(Base64Of("fooba"), "Zm9vYmE=");
  EXPECT_EQ(Base64Of("foobar"), "Zm9vYmFy");
  const unsigned char high[] = {0xFF, 0xFE, 0x00};
  EXPECT_EQ(Base64(high, 3), "//4A");
}

TEST(ReplayDataTest, FramesAndTerrainDecodeToTheirValues) {
  ReplayFrames frames;
  frames.num_links = 1;
  frames.start_time_s = 0.5;
  frames.poses = {1.0f, -2.5f, 0.25f, 0.0f, 0.0f, 0.0f, 1.0f, 3.0f, 4.0f, 5.0f, 0.5f, 0.5f, 0.5f, 0.5f};
  const nlohmann::json j = ReplayFramesJson(frames);
  EXPECT_EQ(j["num_frames"], 2);
  EXPECT_EQ(j["num_links"], 1);
  EXPECT_EQ(j["start_time_s"], 0.5);
  const std::vector<unsigned char> bytes = Unbase64(j["poses"]);
  ASSERT_EQ(bytes.size(), 14 * sizeof(float));
  std::vector<float> decoded(14);
  std::memcpy(decoded.data(), bytes.data(), bytes.size());
  EXPECT_EQ(decoded, frames.poses);

  HeightGrid grid;
  grid.nx = 3;
  grid.ny = 2;
  grid.cell_m = 0.1;
  grid.origin_W = Eigen::Vector2d(-0.15, -0.05);  // cells centred on samples at x = -0.1, 0, 0.1 and y = 0, 0.1
  grid.heights_m = {0.0, 0.01, 0.02, 0.03, 0.04, 0.05};
  const nlohmann::json t = ReplayTerrainJson(grid);
  EXPECT_NEAR(t["x0_m"].get<double>(), -0.1, 1e-12);
  EXPECT_NEAR(t["y0_m"].get<double>(), 0.0, 1e-12);
  EXPECT_EQ(Unbase64(t["heights"]).size(), 6 * sizeof(float));
}

TEST(ReplayDataTest, ScriptElementJsonHasNoLessThanSign) {
  const nlohmann::json j{{"id", "</script><script>alert(1)</script>"}};
  const std::string text = JsonForScriptElement(j);
  EXPECT_EQ(text.find('<'), std::string::npos) << text;
  EXPECT_EQ(nlohmann::json::parse(text), j);  // the same value once parsed
}

}  // namespace
}  // namespace locobench::reports
