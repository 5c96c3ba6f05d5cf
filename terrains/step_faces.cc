#include "terrains/step_faces.h"

#include <algorithm>
#include <map>
#include <tuple>

namespace locobench::terrains {

std::vector<StepTop> StepTops(const StepGeometry& s) {
  const auto& xs = s.x_edges_m();
  const auto& ys = s.y_edges_m();
  struct Open {
    int j0;
    bool continued;
  };
  // Runs open after the previous row, keyed by (first cell, end cell, height).
  std::map<std::tuple<int, int, double>, Open> open;
  std::vector<StepTop> tops;
  auto close = [&](const std::tuple<int, int, double>& key, int j0, int j1) {
    const auto& [i0, i1, z] = key;
    tops.push_back({xs[static_cast<std::size_t>(i0)], xs[static_cast<std::size_t>(i1)],
                    ys[static_cast<std::size_t>(j0)], ys[static_cast<std::size_t>(j1)], z});
  };
  for (int j = 0; j <= s.ny(); ++j) {
    for (auto& [key, run] : open) run.continued = false;
    std::map<std::tuple<int, int, double>, Open> next;
    if (j < s.ny()) {
      for (int i = 0; i < s.nx();) {
        int end = i + 1;
        while (end < s.nx() && s.height(end, j) == s.height(i, j)) ++end;
        const std::tuple<int, int, double> key{i, end, s.height(i, j)};
        const auto it = open.find(key);
        if (it != open.end()) {
          it->second.continued = true;
          next[key] = {it->second.j0, false};
        } else {
          next[key] = {j, false};
        }
        i = end;
      }
    }
    for (const auto& [key, run] : open)
      if (!run.continued) close(key, run.j0, j);
    open = std::move(next);
  }
  return tops;
}

std::vector<StepRiser> StepRisers(const StepGeometry& s) {
  std::vector<StepRiser> risers;
  // Planes between cells a = (i − 1, j) and b = (i, j) (and the same across y); faces of consecutive cells with the
  // same pair of heights are one face.
  for (int pass = 0; pass < 2; ++pass) {
    const bool along_x = pass == 1;  // planes y = const, faces spanning x
    const auto& planes = along_x ? s.y_edges_m() : s.x_edges_m();
    const auto& spans = along_x ? s.x_edges_m() : s.y_edges_m();
    const int num_planes = along_x ? s.ny() : s.nx();
    const int num_spans = along_x ? s.nx() : s.ny();
    for (int p = 1; p < num_planes; ++p) {
      for (int k = 0; k < num_spans;) {
        auto heights = [&](int kk) {
          return along_x ? std::pair{s.height(kk, p - 1), s.height(kk, p)} : std::pair{s.height(p - 1, kk), s.height(p, kk)};
        };
        const auto [before, after] = heights(k);
        int end = k + 1;
        while (end < num_spans && heights(end) == std::pair{before, after}) ++end;
        if (before != after) {
          risers.push_back({along_x, planes[static_cast<std::size_t>(p)], spans[static_cast<std::size_t>(k)],
                            spans[static_cast<std::size_t>(end)], std::min(before, after), std::max(before, after),
                            before < after});
        }
        k = end;
      }
    }
  }
  return risers;
}

}  // namespace locobench::terrains
