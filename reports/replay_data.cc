#include "reports/replay_data.h"

#include <zlib.h>

#include <algorithm>
#include <bit>
#include <cmath>

#include "common/error.h"

namespace locobench::reports {
namespace {

// The page reads the bytes as typed arrays, which have the machine's byte order: little-endian on every browser
// platform, and on every platform this writes from.
static_assert(std::endian::native == std::endian::little, "replay arrays are written little-endian");

template <class T>
std::string Packed(const std::vector<T>& values) {
  const std::vector<unsigned char> deflated = Deflate(values.data(), values.size() * sizeof(T));
  return Base64(deflated.data(), deflated.size());
}

constexpr double kMillimetresPerMetre = 1000.0;
constexpr double kQuaternionScale = 32767.0;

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

std::vector<unsigned char> Deflate(const void* data, size_t size) {
  uLongf length = compressBound(static_cast<uLong>(size));
  std::vector<unsigned char> out(length);
  const int status = compress2(out.data(), &length, static_cast<const Bytef*>(data), static_cast<uLong>(size), 6);
  LOCO_DEMAND(status == Z_OK, "zlib compress2 failed: " + std::to_string(status));
  out.resize(length);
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
    parts.push_back({{"link", part.link}, {"vertices", Packed(vertices)}, {"triangles", Packed(triangles)}});
  }
  return {{"links", robot.link_names}, {"parts", parts}};
}

nlohmann::json ReplayTerrainJson(const HeightGrid& grid) {
  const std::vector<float> heights(grid.heights_m.begin(), grid.heights_m.end());
  return {{"nx", grid.nx},
          {"ny", grid.ny},
          {"cell_m", grid.cell_m},
          {"x0_m", grid.origin_W.x() + grid.cell_m / 2.0},
          {"y0_m", grid.origin_W.y() + grid.cell_m / 2.0},
          {"heights", Packed(heights)}};
}

std::vector<std::int16_t> QuantizedPoses(const ReplayFrames& frames, const Eigen::Vector3d& origin_m) {
  const size_t per_frame = 7 * static_cast<size_t>(frames.num_links);
  std::vector<std::int16_t> out;
  std::vector<long> previous(per_frame, 0);  // the last frame's quantized values
  std::vector<double> last_quaternion(4 * static_cast<size_t>(frames.num_links), 0.0);
  std::vector<long> value(per_frame);
  for (int k = 0; k < frames.num_frames(); ++k) {
    const float* pose = &frames.poses[static_cast<size_t>(k) * per_frame];
    bool fits = true;
    for (int l = 0; l < frames.num_links; ++l) {
      const float* p = pose + 7 * l;
      long* v = &value[7 * static_cast<size_t>(l)];
      for (int a = 0; a < 3; ++a) v[a] = std::lround((p[a] - origin_m[a]) * kMillimetresPerMetre);
      // q and −q are one rotation: keep the one nearer the last frame's, so that differences stay small.
      double* last = &last_quaternion[4 * static_cast<size_t>(l)];
      const double dot = p[3] * last[0] + p[4] * last[1] + p[5] * last[2] + p[6] * last[3];
      const double sign = dot < 0.0 ? -1.0 : 1.0;
      for (int a = 0; a < 4; ++a) {
        last[a] = sign * p[3 + a];
        v[3 + a] = std::lround(std::clamp(last[a], -1.0, 1.0) * kQuaternionScale);
      }
      for (int a = 0; a < 3; ++a) fits = fits && std::abs(v[a] - previous[7 * l + a]) <= 32767;
    }
    if (!fits) break;
    for (size_t i = 0; i < per_frame; ++i) {
      long delta = value[i] - previous[i];
      if (i % 7 >= 3) delta = static_cast<std::int16_t>(static_cast<std::uint16_t>(delta & 0xFFFF));  // modulo 2¹⁶
      out.push_back(static_cast<std::int16_t>(delta));
      previous[i] = value[i];
    }
  }
  return out;
}

nlohmann::json ReplayFramesJson(const ReplayFrames& frames) {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  if (frames.num_frames() > 0) origin = Eigen::Vector3d(frames.poses[0], frames.poses[1], frames.poses[2]);
  const std::vector<std::int16_t> poses = QuantizedPoses(frames, origin);
  const size_t kept = frames.num_links == 0 ? 0 : poses.size() / (7 * static_cast<size_t>(frames.num_links));
  return {{"rate_hz", frames.rate_hz},
          {"start_time_s", frames.start_time_s},
          {"num_frames", kept},
          {"num_links", frames.num_links},
          {"origin_m", {origin.x(), origin.y(), origin.z()}},
          {"poses", Packed(poses)}};
}

std::string JsonForScriptElement(const nlohmann::json& j) {
  // '<' occurs only inside JSON strings, where \u003c means the same character.
  const std::string text = j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    if (c == '<')
      out += "\\u003c";
    else
      out += c;
  }
  return out;
}

}  // namespace locobench::reports
