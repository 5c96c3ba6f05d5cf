#include "terrains/terrain_stats.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "common/error.h"

namespace locobench::terrains {
namespace {

double Median(std::vector<double> values) {
  LOCO_DEMAND(!values.empty(), "median of nothing");
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

double ParamOf(const ResolvedTerrain& r, const std::string& name) {
  for (const auto& [key, value] : r.params)
    if (key == name) return value;
  LOCO_DEMAND(false, "resolved terrain has no parameter " + name);
  return 0.0;
}

// A height change between neighbouring samples larger than this is an edge (heights are quantised to ≥ 1 mm steps
// or exact, so anything above rounding noise counts).
constexpr double kEdgeTolerance_m = 1e-6;

struct Edge {
  int index;    // the first sample after the change
  double rise_m;
};

std::vector<Edge> EdgesAlongRow(const Heightfield& hf, int iy, int ix_begin, int ix_end) {
  std::vector<Edge> edges;
  for (int ix = ix_begin + 1; ix < ix_end; ++ix) {
    const double rise = hf.at(ix, iy) - hf.at(ix - 1, iy);
    if (std::abs(rise) > kEdgeTolerance_m) edges.push_back({ix, rise});
  }
  return edges;
}

// Adds the step statistics of a run of same-direction edges.
void AddStepStatistics(const std::vector<Edge>& flight, double cell_m, TerrainStatistics* out) {
  out->push_back({"num_steps", static_cast<double>(flight.size())});
  if (flight.empty()) return;
  std::vector<double> rises, treads;
  for (std::size_t k = 0; k < flight.size(); ++k) {
    rises.push_back(std::abs(flight[k].rise_m));
    if (k > 0) treads.push_back((flight[k].index - flight[k - 1].index) * cell_m);
  }
  out->push_back({"step_height_m", Median(rises)});
  out->push_back({"step_height_min_m", *std::min_element(rises.begin(), rises.end())});
  out->push_back({"step_height_max_m", *std::max_element(rises.begin(), rises.end())});
  if (!treads.empty()) {
    out->push_back({"tread_m", Median(treads)});
    out->push_back({"tread_min_m", *std::min_element(treads.begin(), treads.end())});
    out->push_back({"tread_max_m", *std::max_element(treads.begin(), treads.end())});
  }
  // Every edge changes height between two neighbouring samples: the riser is a ramp of one cell. Measure the longest
  // run of consecutive changing cells to show it.
  int longest = 0, run = 0;
  for (std::size_t k = 0; k < flight.size(); ++k) {
    run = (k > 0 && flight[k].index == flight[k - 1].index + 1) ? run + 1 : 1;
    longest = std::max(longest, run);
  }
  out->push_back({"riser_ramp_m", longest * cell_m});
}

void MeasurePyramidStairs(const Heightfield& hf, TerrainStatistics* out) {
  const int iy = hf.ny() / 2;
  AddStepStatistics(EdgesAlongRow(hf, iy, 0, hf.nx() / 2 + 1), hf.cell_size_m(), out);
}

void MeasureStraightStairs(const Heightfield& hf, TerrainStatistics* out) {
  const int iy = hf.ny() / 2;
  const std::vector<Edge> edges = EdgesAlongRow(hf, iy, 0, hf.nx());
  std::vector<Edge> up, down;
  for (const Edge& e : edges) (e.rise_m > 0 ? up : down).push_back(e);
  AddStepStatistics(up, hf.cell_size_m(), out);
  if (!up.empty() && !down.empty()) out->push_back({"landing_m", (down.front().index - up.back().index) * hf.cell_size_m()});
  TerrainStatistics down_stats;
  AddStepStatistics(down, hf.cell_size_m(), &down_stats);
  for (const auto& s : down_stats) out->push_back({"down_" + s.name, s.value});
}

// Least-squares fit h = a + s·b over the face samples, b the distance to the nearest border.
void MeasureSlope(const Heightfield& hf, const ResolvedTerrain& r, bool rough, TerrainStatistics* out) {
  const double cell = hf.cell_size_m();
  const double cap_m = std::max(0.0, 0.5 * std::min(hf.size_m().x(), hf.size_m().y()) - 0.5 * ParamOf(r, "platform_m"));
  double sb = 0, sh = 0, sbb = 0, sbh = 0, n = 0;
  std::vector<std::pair<double, double>> samples;
  for (int iy = 0; iy < hf.ny(); ++iy) {
    for (int ix = 0; ix < hf.nx(); ++ix) {
      const double b = std::min(std::min(ix, hf.nx() - 1 - ix), std::min(iy, hf.ny() - 1 - iy)) * cell;
      if (b > cap_m - cell) continue;  // platform and its edge
      const double h = hf.at(ix, iy);
      samples.emplace_back(b, h);
      sb += b, sh += h, sbb += b * b, sbh += b * h, n += 1;
    }
  }
  if (n < 2 || sbb * n - sb * sb <= 0) {
    out->push_back({"slope", 0.0});
    return;
  }
  const double s = (n * sbh - sb * sh) / (n * sbb - sb * sb);
  const double a = (sh - s * sb) / n;
  out->push_back({"slope", std::abs(s)});
  if (rough) {
    double sum_sq = 0;
    for (const auto& [b, h] : samples) sum_sq += (h - a - s * b) * (h - a - s * b);
    out->push_back({"roughness_rms_m", std::sqrt(sum_sq / n)});
  }
}

double RmsAboutMean(const std::vector<double>& values) {
  double mean = 0;
  for (double v : values) mean += v;
  mean /= static_cast<double>(values.size());
  double sum_sq = 0;
  for (double v : values) sum_sq += (v - mean) * (v - mean);
  return std::sqrt(sum_sq / static_cast<double>(values.size()));
}

// Most frequent value (ties: the smaller one).
int Mode(const std::vector<int>& values) {
  std::map<int, int> counts;
  for (int v : values) ++counts[v];
  int best = 0, best_count = 0;
  for (const auto& [v, c] : counts)
    if (c > best_count) best = v, best_count = c;
  return best;
}

void MeasureSteppingStones(const Heightfield& hf, const ResolvedTerrain& r, TerrainStatistics* out) {
  const double hole_threshold_m = -0.5 * ParamOf(r, "hole_depth_m");
  const double platform_half_m = 0.5 * ParamOf(r, "platform_m");
  std::vector<int> stone_runs, hole_runs;
  for (int iy = 0; iy < hf.ny(); ++iy) {
    const double y = hf.SamplePosition(0, iy).y() - hf.centre_m().y();
    if (std::abs(y) < platform_half_m + hf.cell_size_m()) continue;  // rows through the platform
    int stones = 0;
    for (int ix = 0; ix < hf.nx(); ++ix) stones += hf.at(ix, iy) > hole_threshold_m;
    if (stones < hf.nx() / 3) continue;  // a row of the gap between stone rows
    // Runs that do not touch either end of the row.
    int start = 0;
    for (int ix = 1; ix <= hf.nx(); ++ix) {
      const bool end = ix == hf.nx() || ((hf.at(ix, iy) > hole_threshold_m) != (hf.at(start, iy) > hole_threshold_m));
      if (!end) continue;
      if (start > 0 && ix < hf.nx()) (hf.at(start, iy) > hole_threshold_m ? stone_runs : hole_runs).push_back(ix - start);
      start = ix;
    }
  }
  out->push_back({"stone_size_m", stone_runs.empty() ? 0.0 : Mode(stone_runs) * hf.cell_size_m()});
  out->push_back({"stone_gap_m", hole_runs.empty() ? 0.0 : Mode(hole_runs) * hf.cell_size_m()});
  out->push_back({"hole_depth_m", -hf.min_height_m()});
}

void MeasureGap(const Heightfield& hf, TerrainStatistics* out) {
  const int iy = hf.ny() / 2;
  const double threshold_m = 0.5 * (hf.min_height_m() + hf.max_height_m());
  int low = 0;
  if (hf.max_height_m() - hf.min_height_m() > kEdgeTolerance_m)
    for (int ix = hf.nx() / 2; ix < hf.nx(); ++ix) low += hf.at(ix, iy) < threshold_m;
  out->push_back({"gap_width_m", low * hf.cell_size_m()});
  out->push_back({"gap_depth_m", hf.max_height_m() - hf.min_height_m()});
}

}  // namespace

TerrainStatistics MeasureTerrain(const Heightfield& hf, const ResolvedTerrain& r) {
  TerrainStatistics out = {{"min_height_m", hf.min_height_m()}, {"max_height_m", hf.max_height_m()}};
  const std::string& t = r.type;
  if (t == "pyramid_stairs_up" || t == "pyramid_stairs_down") {
    MeasurePyramidStairs(hf, &out);
  } else if (t == "stairs_straight") {
    MeasureStraightStairs(hf, &out);
  } else if (t == "pyramid_slope_up" || t == "pyramid_slope_down") {
    MeasureSlope(hf, r, false, &out);
  } else if (t == "rough_slope") {
    MeasureSlope(hf, r, true, &out);
  } else if (t == "random_uniform") {
    out.push_back({"roughness_rms_m", RmsAboutMean(hf.heights_m())});
  } else if (t == "discrete_obstacles") {
    out.push_back({"obstacle_height_m", std::max(hf.max_height_m(), -hf.min_height_m())});
  } else if (t == "stepping_stones") {
    MeasureSteppingStones(hf, r, &out);
  } else if (t == "gaps") {
    MeasureGap(hf, &out);
  } else if (t == "pits") {
    out.push_back({"pit_depth_m", hf.max_height_m() - hf.min_height_m()});
  } else if (t == "waves") {
    out.push_back({"wave_amplitude_m", 0.5 * (hf.max_height_m() - hf.min_height_m())});
  }
  return out;
}

std::optional<double> FindStatistic(const TerrainStatistics& statistics, const std::string& name) {
  for (const auto& s : statistics)
    if (s.name == name) return s.value;
  return std::nullopt;
}

}  // namespace locobench::terrains
