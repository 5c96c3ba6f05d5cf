// Per-episode trace: the time series of one episode as a table of named columns, written as CSV for the episodes a
// suite marks, and read back by the plots (plots read files, never the live simulation: style.md convention 9).
//
// Columns (SI units in the names; frames as in metrics/base_frames.h):
//   time_s, segment, cmd_vx_mps, cmd_vy_mps, cmd_yaw_rate_radps       command in the yaw-aligned frame Y
//   vx_mps, vy_mps, yaw_rate_radps                                   measured base velocity in Y, yaw rate
//   p_WB_x_m, p_WB_y_m, p_WB_z_m, roll_rad, pitch_rad, yaw_rad, terrain_under_base_m
//   per foot F in FL, FR, RL, RR: F_x_m, F_y_m, F_z_m (foot frame in W), F_terrain_m (terrain z under the foot),
//     F_force_N (normal contact force), F_desired_contact (blank without a gait), F_sole_z_m (bottom of the foot
//     sphere: F_z_m minus its radius), F_sole_ground_m (terrain under the sole: where the sphere's bottom rests, on
//     a tread's edge while the centre is past it; EpisodeSample::sole_ground_height_m)
//   per joint J (EpisodeRecord::joint_names, else j0, j1, …): J_q_rad, J_qd_radps, J_tau_nm
// CSV: one header line, then one line per control step; numbers as the shortest text of the nearest float (about 7
// significant digits; metrics are computed from the full-precision record, never from a trace); a non-finite value
// is an empty field (read back as NaN in memory). Results directories keep traces gzip-compressed (.csv.gz).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "metrics/episode_record.h"

namespace locobench::reports {

struct Trace {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;  // rows[i][c]: sample i, column c

  // Index of a column; -1 when absent.
  int ColumnIndex(std::string_view name) const;
  bool Has(std::string_view name) const { return ColumnIndex(name) >= 0; }
  // One column as a vector (throws InternalError when absent: callers check Has for optional columns).
  std::vector<double> Column(std::string_view name) const;
};

Trace MakeTrace(const metrics::EpisodeRecord& record);

// Rows 0, k, 2k, … and the last row (so the episode's end is kept); k ≥ 1.
Trace EveryKthRow(const Trace& trace, size_t k);

std::string TraceToCsv(const Trace& trace);
// Atomic; gzip-compressed when the path ends in ".gz".
void WriteTraceCsv(const Trace& trace, const std::string& path);
// Plain or gzip-compressed CSV (told by the content, not the name). Throws InputError(path, "line N", what) on a
// malformed file.
Trace ReadTraceCsv(const std::string& path);
Trace TraceFromCsv(const std::string& text, const std::string& source);

}  // namespace locobench::reports
