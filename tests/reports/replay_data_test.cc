// The replay data's encoding (reports/replay_data.h): RFC 4648 base64 of deflated little-endian arrays that decode to
// the values written (poses to 1 mm and 1/32767 through their frame differences), and JSON that cannot end its
// <script> element.
#include "reports/replay_data.h"

#include <gtest/gtest.h>
#include <zlib.h>

#include <Eigen/Geometry>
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

// What the page does: base64, inflate, the typed array.
template <class T>
std::vector<T> Unpack(const std::string& base64) {
  const std::vector<unsigned char> deflated = Unbase64(base64);
  std::vector<unsigned char> bytes(1 << 20);
  uLongf length = bytes.size();
  EXPECT_EQ(uncompress(bytes.data(), &length, deflated.data(), deflated.size()), Z_OK);
  std::vector<T> out(length / sizeof(T));
  std::memcpy(out.data(), bytes.data(), out.size() * sizeof(T));
  return out;
}

// The page's reading of the stored poses (reports/replay_viewer.cc posesOf).
std::vector<double> DecodePoses(const nlohmann::json& frames) {
  const std::vector<std::int16_t> d = Unpack<std::int16_t>(frames["poses"]);
  const size_t n = 7 * frames["num_links"].get<size_t>();
  std::vector<double> value(n, 0.0), out;
  for (size_t i = 0; i < d.size(); ++i) {
    const size_t c = i % n, a = c % 7;
    if (a < 3) {
      value[c] += d[i];
      out.push_back(frames["origin_m"][a].get<double>() + value[c] / 1000.0);
    } else {
      value[c] = std::fmod(std::fmod(value[c] + d[i] + 32768.0, 65536.0) + 65536.0, 65536.0) - 32768.0;
      out.push_back(value[c] / 32767.0);
    }
  }
  return out;
}

TEST(ReplayDataTest, PosesDecodeToTheirValuesAndStopAtAnExplosion) {
  ReplayFrames frames;
  frames.num_links = 2;
  frames.start_time_s = 0.5;
  const auto add = [&frames](const Eigen::Vector3d& p0, const Eigen::Quaterniond& q0, const Eigen::Vector3d& p1,
                             const Eigen::Quaterniond& q1) {
    for (const auto& [p, q] : {std::pair{p0, q0}, std::pair{p1, q1}}) {
      for (double v : {p.x(), p.y(), p.z(), q.x(), q.y(), q.z(), q.w()}) frames.poses.push_back(static_cast<float>(v));
    }
  };
  const Eigen::Quaterniond turn(Eigen::AngleAxisd(3.0, Eigen::Vector3d(0.3, -0.2, 0.9).normalized()));
  add({100.0, -50.0, 0.3}, Eigen::Quaterniond::Identity(), {100.2, -50.1, 0.25}, turn);
  // The next frame: the base 31 m on (a jump that still fits 16 bits) and link 1's quaternion given with the other
  // sign, which the encoding flips back; then a 40 m jump, which does not fit.
  add({131.0, -50.0, 0.3}, Eigen::Quaterniond(Eigen::AngleAxisd(-3.1, Eigen::Vector3d::UnitZ())), {131.2, -50.1, 0.25},
      Eigen::Quaterniond(-turn.coeffs()));
  add({171.0, -50.0, 0.3}, Eigen::Quaterniond::Identity(), {171.2, -50.1, 0.25}, turn);
  const nlohmann::json j = ReplayFramesJson(frames);
  EXPECT_EQ(j["num_frames"], 2);  // the 40 m jump is cut
  EXPECT_EQ(j["num_links"], 2);
  EXPECT_EQ(j["start_time_s"], 0.5);
  EXPECT_NEAR(j["origin_m"][0].get<double>(), 100.0, 1e-4);
  const std::vector<double> decoded = DecodePoses(j);
  ASSERT_EQ(decoded.size(), 2u * 2u * 7u);
  for (size_t f = 0; f < 2; ++f) {
    for (size_t l = 0; l < 2; ++l) {
      const size_t o = (f * 2 + l) * 7;
      for (size_t a = 0; a < 3; ++a) EXPECT_NEAR(decoded[o + a], frames.poses[o + a], 0.5e-3 + 1e-5) << o + a;
      const Eigen::Quaterniond want(frames.poses[o + 6], frames.poses[o + 3], frames.poses[o + 4], frames.poses[o + 5]);
      const Eigen::Quaterniond got(decoded[o + 6], decoded[o + 3], decoded[o + 4], decoded[o + 5]);
      EXPECT_LT(want.angularDistance(got.normalized()), 1e-4) << f << " " << l;
    }
  }
  // Link 1's second quaternion was stored with the first's sign: its differences stay small.
  const std::vector<std::int16_t> stored = QuantizedPoses(frames, Eigen::Vector3d(100.0, -50.0, 0.3));
  for (size_t a = 3; a < 7; ++a) EXPECT_LT(std::abs(stored[14 + 7 + a]), 200) << a;
}

TEST(ReplayDataTest, TerrainAndRobotArraysDecodeToTheirValues) {
  HeightGrid grid;
  grid.nx = 3;
  grid.ny = 2;
  grid.cell_m = 0.1;
  grid.origin_W = Eigen::Vector2d(-0.15, -0.05);  // cells centred on samples at x = -0.1, 0, 0.1 and y = 0, 0.1
  grid.heights_m = {0.0, 0.01, 0.02, 0.03, 0.04, 0.05};
  const nlohmann::json t = ReplayTerrainJson(grid);
  EXPECT_NEAR(t["x0_m"].get<double>(), -0.1, 1e-12);
  EXPECT_NEAR(t["y0_m"].get<double>(), 0.0, 1e-12);
  const std::vector<float> heights = Unpack<float>(t["heights"]);
  ASSERT_EQ(heights.size(), 6u);
  for (size_t i = 0; i < 6; ++i) EXPECT_EQ(heights[i], static_cast<float>(grid.heights_m[i]));

  ReplayRobot robot;
  robot.link_names = {"base"};
  robot.parts.push_back(BoxPart(Eigen::Vector3d(0.4, 0.2, 0.1)));
  robot.parts[0].link = 0;
  const nlohmann::json r = ReplayRobotJson(robot);
  EXPECT_EQ(r["links"], nlohmann::json::array({"base"}));
  EXPECT_EQ(Unpack<float>(r["parts"][0]["vertices"]).size(), 24u);
  const std::vector<std::uint32_t> triangles = Unpack<std::uint32_t>(r["parts"][0]["triangles"]);
  ASSERT_EQ(triangles.size(), 36u);
  EXPECT_EQ(triangles[0], static_cast<std::uint32_t>(robot.parts[0].triangles[0][0]));
}

TEST(ReplayDataTest, ScriptElementJsonHasNoLessThanSign) {
  const nlohmann::json j{{"id", "</script><script>alert(1)</script>"}};
  const std::string text = JsonForScriptElement(j);
  EXPECT_EQ(text.find('<'), std::string::npos) << text;
  EXPECT_EQ(nlohmann::json::parse(text), j);  // the same value once parsed
}

}  // namespace
}  // namespace locobench::reports
