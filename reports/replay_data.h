// The replay data report.html carries (docs/results.md "report.html"): JSON whose bulk arrays are little-endian
// float32 / uint32 in base64, so that a 20 s episode's poses stay a few hundred kilobytes and the page decodes them
// with atob and a typed array (no fetch: Chromium forbids it for file:// pages).
//
//   robot:   {"links": [name…], "parts": [{"link": i, "vertices": f32 (n × 3, link frame) , "triangles": u32 (m × 3)}]}
//   terrain: {"nx", "ny", "cell_m", "x0_m", "y0_m", "heights": f32 (ny × nx, row-major)}   sample (ix, iy) at
//            (x0 + ix·cell, y0 + iy·cell)
//   frames:  {"rate_hz", "start_time_s", "num_frames", "num_links", "poses": f32 (frames × links × 7: p_WL, quat xyzw)}
#pragma once

#include <cstddef>
#include <nlohmann/json.hpp>
#include <string>

#include "reports/height_grid.h"
#include "reports/replay_frames.h"
#include "reports/replay_geometry.h"

namespace locobench::reports {

std::string Base64(const void* data, size_t size);

nlohmann::json ReplayRobotJson(const ReplayRobot& robot);
// The grid's cells centred on the height samples (as bench's HeightGrid is made): sample (ix, iy) lies at the cell's
// centre.
nlohmann::json ReplayTerrainJson(const HeightGrid& grid);
nlohmann::json ReplayFramesJson(const ReplayFrames& frames);

// JSON to inline in <script type="application/json">: '<' is written \u003c so that no string ends the element.
std::string JsonForScriptElement(const nlohmann::json& j);

}  // namespace locobench::reports
