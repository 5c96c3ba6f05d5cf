#include "reports/replay_data.h"

#include <bit>
#include <cstdint>
#include <vector>

namespace locobench::reports {
namespace {

// The page reads the bytes as a typed array, which has the machine's byte order: little-endian on every browser
// platform, and on every platform this writes from.
static_assert(std::endian::native == std::endian::little, "replay arrays are written little-endian");

template <class T>
std::string ArrayBase64(const std::vector<T>& values) {
  return Base64(values.data(), values.size() * sizeof(T));
}

}  // namespace

std::string Base64(const void* data, size_t size) {
  static constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  const auto* bytes = static_cast<const unsigned char*>(data);
  std::string out;
  out.reserve((size + 2) / 3 * 4);
  for (size_t i = 0; i < size; i += 3) {
    const size_t n = std::min<size_t>(3, size - i);
    const std::uint32_t chunk = (std::uint32_t{bytes[i]} << 16) | (n > 1 ? std::uint32_t{bytes[i + 1]} << 8 : 0u) |
                                (n > 2 ? std::uint32_t{bytes[i + 2]} : 0u);
    out += kAlphabet[(chunk >> 18) & 63];
    out += kAlphabet[(chunk >> 12) & 63];
    out += n > 1 ? kAlphabet[(chunk >> 6) & 63] : '=';
    out += n > 2 ? kAlphabet[chunk & 63] : '=';
  }
  return out;
}

nlohmann::json ReplayRobotJson(const ReplayRobot& robot) {
  nlohmann::json parts = nlohmann::json::array();
  for (const ReplayPart& part : robot.parts) {
    std::vector<float> vertices;
    for (const auto& v : part.vertices_L) vertices.insert(vertices.end(), v.begin(), v.end());
    std::vector<std::uint32_t> triangles;
    for (const auto& t : part.triangles) {
      for (int index : t) triangles.push_back(static_cast<std::uint32_t>(index));
    }
    parts.push_back({{"link", part.link}, {"vertices", ArrayBase64(vertices)}, {"triangles", ArrayBase64(triangles)}});
  }
  return {{"links", robot.link_names}, {"parts", parts}};
}

nlohmann::json ReplayTerrainJson(const HeightGrid& grid) {
  std::vector<float> heights(grid.heights_m.begin(), grid.heights_m.end());
  return {{"nx", grid.nx},
          {"ny", grid.ny},
          {"cell_m", grid.cell_m},
          {"x0_m", grid.origin_W.x() + grid.cell_m / 2.0},
          {"y0_m", grid.origin_W.y() + grid.cell_m / 2.0},
          {"heights", ArrayBase64(heights)}};
}

nlohmann::json ReplayFramesJson(const ReplayFrames& frames) {
  return {{"rate_hz", frames.rate_hz},
          {"start_time_s", frames.start_time_s},
          {"num_frames", frames.num_frames()},
          {"num_links", frames.num_links},
          {"poses", ArrayBase64(frames.poses)}};
}

std::string JsonForScriptElement(const nlohmann::json& j) {
  // '<' occurs only inside JSON strings, where \u003c means the same character.
  const std::string text = j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    if (c == '<') out += "\\u003c";
    else out += c;
  }
  return out;
}

}  // namespace locobench::reports
