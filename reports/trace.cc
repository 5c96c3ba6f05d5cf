#include "reports/trace.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include "common/error.h"
#include "common/input_file.h"
#include "common/output_file.h"
#include "metrics/base_frames.h"
#include "metrics/foot_contact.h"
#include "reports/gzip.h"

namespace locobench::reports {

int Trace::ColumnIndex(std::string_view name) const {
  for (size_t c = 0; c < columns.size(); ++c) {
    if (columns[c] == name) return static_cast<int>(c);
  }
  return -1;
}

std::vector<double> Trace::Column(std::string_view name) const {
  const int c = ColumnIndex(name);
  LOCO_DEMAND(c >= 0, "trace has no column " + std::string(name));
  std::vector<double> out;
  out.reserve(rows.size());
  for (const std::vector<double>& row : rows) out.push_back(row[static_cast<size_t>(c)]);
  return out;
}

Trace MakeTrace(const metrics::EpisodeRecord& record) {
  Trace t;
  t.columns = {"time_s",   "segment",  "cmd_vx_mps", "cmd_vy_mps", "cmd_yaw_rate_radps", "vx_mps",   "vy_mps",
               "yaw_rate_radps", "p_WB_x_m", "p_WB_y_m", "p_WB_z_m", "roll_rad", "pitch_rad", "yaw_rad",
               "terrain_under_base_m"};
  for (std::string_view foot : metrics::kFootNames) {
    const std::string f(foot);
    for (const char* suffix :
         {"_x_m", "_y_m", "_z_m", "_terrain_m", "_force_N", "_desired_contact", "_sole_z_m", "_sole_ground_m"}) {
      t.columns.push_back(f + suffix);
    }
  }
  Eigen::Index nq = 0;
  for (const metrics::EpisodeSample& s : record.samples) nq = std::max(nq, s.state.q.size());
  std::vector<std::string> joints;
  for (Eigen::Index j = 0; j < nq; ++j) {
    if (static_cast<size_t>(j) < record.joint_names.size()) {
      joints.push_back(record.joint_names[static_cast<size_t>(j)]);
    } else {
      std::string name = std::to_string(j);  // appended, not "j" + …: GCC 12 warns falsely (-Wrestrict) on that
      name.insert(name.begin(), 'j');
      joints.push_back(std::move(name));
    }
  }
  for (const std::string& j : joints) {
    for (const char* suffix : {"_q_rad", "_qd_radps", "_tau_nm"}) t.columns.push_back(j + suffix);
  }
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  const auto at = [](const Eigen::VectorXd& v, Eigen::Index j) { return j < v.size() ? v[j] : kNaN; };
  for (const metrics::EpisodeSample& s : record.samples) {
    const Eigen::Vector3d v_Y = metrics::BaseVelocityInYawFrame(s.state);
    const metrics::RollPitch rp = metrics::RollPitchOf(s.state.R_WB);
    std::vector<double> row{s.state.time_s,
                            static_cast<double>(s.command_segment),
                            s.command.vx_mps,
                            s.command.vy_mps,
                            s.command.yaw_rate_radps,
                            v_Y.x(),
                            v_Y.y(),
                            metrics::BaseYawRate(s.state),
                            s.state.p_WB.x(),
                            s.state.p_WB.y(),
                            s.state.p_WB.z(),
                            rp.roll_rad,
                            rp.pitch_rad,
                            robots::YawOf(s.state.R_WB),
                            s.terrain_height_under_base_m};
    for (size_t f = 0; f < 4; ++f) {
      row.insert(row.end(), {s.state.p_WF[f].x(), s.state.p_WF[f].y(), s.state.p_WF[f].z(),
                             s.terrain_height_under_foot_m[f], s.state.foot_normal_force_N[f], s.desired_contact[f],
                             s.state.p_WF[f].z() - record.foot_radius_m[f], s.sole_ground_height_m[f]});
    }
    for (Eigen::Index j = 0; j < nq; ++j) row.insert(row.end(), {at(s.state.q, j), at(s.state.qd, j), at(s.state.tau, j)});
    t.rows.push_back(std::move(row));
  }
  return t;
}

Trace EveryKthRow(const Trace& trace, size_t k) {
  LOCO_DEMAND(k >= 1, "EveryKthRow: k must be at least 1");
  Trace out;
  out.columns = trace.columns;
  for (size_t i = 0; i < trace.rows.size(); i += k) out.rows.push_back(trace.rows[i]);
  if (!trace.rows.empty() && (trace.rows.size() - 1) % k != 0) out.rows.push_back(trace.rows.back());
  return out;
}

std::string TraceToCsv(const Trace& trace) {
  std::string out;
  for (size_t c = 0; c < trace.columns.size(); ++c) {
    if (c > 0) out += ',';
    out += trace.columns[c];
  }
  out += '\n';
  // Shortest text that reads back as the same float (std::to_chars): a trace is for plots and replays, where 7
  // significant digits are more than a pixel; the metrics come from the full-precision record. Doubles' 17 digits
  // are noise that gzip cannot compress (a trot trace: 5.0 MB as doubles, 2.6 MB as floats, before gzip).
  char buf[32];
  for (const std::vector<double>& row : trace.rows) {
    LOCO_DEMAND(row.size() == trace.columns.size(), "trace row width differs from the header");
    for (size_t c = 0; c < row.size(); ++c) {
      if (c > 0) out += ',';
      if (std::isfinite(row[c])) {
        out.append(buf, std::to_chars(buf, buf + sizeof(buf), static_cast<float>(row[c])).ptr);
      }
    }
    out += '\n';
  }
  return out;
}

void WriteTraceCsv(const Trace& trace, const std::string& path) {
  const std::string csv = TraceToCsv(trace);
  WriteFileAtomically(path, path.ends_with(".gz") ? GzipCompress(csv) : csv);
}

Trace TraceFromCsv(const std::string& text, const std::string& source) {
  Trace t;
  std::istringstream in(text);
  std::string line;
  int line_no = 0;
  const auto split = [](const std::string& s) {
    std::vector<std::string> fields;
    size_t start = 0;
    while (true) {
      const size_t comma = s.find(',', start);
      fields.push_back(s.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
    return fields;
  };
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    std::vector<std::string> fields = split(line);
    if (t.columns.empty()) {
      t.columns = std::move(fields);
      continue;
    }
    if (fields.size() != t.columns.size()) {
      throw InputError(source, "line " + std::to_string(line_no),
                       "has " + std::to_string(fields.size()) + " fields, the header " +
                           std::to_string(t.columns.size()));
    }
    std::vector<double> row;
    row.reserve(fields.size());
    for (size_t c = 0; c < fields.size(); ++c) {
      if (fields[c].empty()) {
        row.push_back(std::numeric_limits<double>::quiet_NaN());
        continue;
      }
      double v = 0.0;
      const auto [ptr, ec] = std::from_chars(fields[c].data(), fields[c].data() + fields[c].size(), v);
      if (ec != std::errc() || ptr != fields[c].data() + fields[c].size()) {
        throw InputError(source, "line " + std::to_string(line_no) + ", column " + t.columns[c],
                         "not a number: \"" + fields[c] + "\"");
      }
      row.push_back(v);
    }
    t.rows.push_back(std::move(row));
  }
  if (t.columns.empty()) throw InputError(source, "", "empty trace (no header line)");
  return t;
}

Trace ReadTraceCsv(const std::string& path) {
  const std::string bytes = ReadInputFile(path, "the file");
  return TraceFromCsv(IsGzip(bytes) ? GzipDecompress(bytes, path) : bytes, path);
}

}  // namespace locobench::reports
