// The replay data report.html carries (docs/results.md "report.html"): JSON whose bulk arrays are little-endian
// binary, deflated (zlib format, which the page inflates with DecompressionStream("deflate")) and base64-encoded; no
// fetch, which Chromium forbids for file:// pages.
//
//   robot:   {"links": [name…], "parts": [{"link": i, "vertices": f32 (n × 3, link frame), "triangles": u32 (m × 3)}]}
//   terrain: {"nx", "ny", "cell_m", "x0_m", "y0_m", "heights": f32 (ny × nx, row-major)}   sample (ix, iy) at
//            (x0 + ix·cell, y0 + iy·cell)
//   frames:  {"rate_hz", "start_time_s", "num_frames", "num_links", "origin_m": [x, y, z],
//             "poses": i16 (frames × links × 7)}
// A pose is p_WL − origin in millimetres, then R_WL's quaternion (x, y, z, w) × 32767, sign chosen to continue the
// previous frame's. Frame 0 is stored as it is, every later frame as its difference from the one before: positions
// sum plainly, quaternion components modulo 2¹⁶ (back into [−32767, 32767]). Small differences are what makes the
// deflate pay: a 20 s Go1 episode's poses shrink from 180 KB of float32 to about 50 KB. 1 mm and 3·10⁻⁵ are far below
// what a screen shows.
#pragma once

#include <cstddef>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "reports/height_grid.h"
#include "reports/replay_frames.h"
#include "reports/replay_geometry.h"

namespace locobench::reports {

std::string Base64(const void* data, size_t size);
// zlib's compress2 (RFC 1950), as the page's DecompressionStream("deflate") reads it.
std::vector<unsigned char> Deflate(const void* data, size_t size);

nlohmann::json ReplayRobotJson(const ReplayRobot& robot);
// The grid's cells centred on the height samples (as bench's HeightGrid is made): sample (ix, iy) lies at the cell's
// centre.
nlohmann::json ReplayTerrainJson(const HeightGrid& grid);
// Frames stop before the first one whose difference does not fit in 16 bits (a base that moved 32 m in one frame:
// an exploding simulation).
nlohmann::json ReplayFramesJson(const ReplayFrames& frames);
// The int16 poses as stored (before deflate), for tests: QuantizedPoses(frames).size() == 7 × links × frames kept.
std::vector<std::int16_t> QuantizedPoses(const ReplayFrames& frames, const Eigen::Vector3d& origin_m);

// JSON to inline in <script type="application/json">: '<' is written \u003c so that no string ends the element.
std::string JsonForScriptElement(const nlohmann::json& j);

}  // namespace locobench::reports
