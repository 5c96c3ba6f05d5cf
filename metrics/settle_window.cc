#include "metrics/settle_window.h"

#include <algorithm>

namespace locobench::metrics {

std::vector<bool> SteadySampleMask(const EpisodeRecord& record) {
  std::vector<double> starts_s{0.0};
  starts_s.insert(starts_s.end(), record.command_change_times_s.begin(), record.command_change_times_s.end());
  std::sort(starts_s.begin(), starts_s.end());

  std::vector<bool> mask(record.samples.size(), false);
  for (size_t i = 0; i < record.samples.size(); ++i) {
    const double t_s = record.samples[i].state.time_s;
    // Latest segment start at or before t (the first start, 0, when t precedes all of them).
    double t0_s = starts_s.front();
    for (double s : starts_s) {
      if (s <= t_s + 1e-9) t0_s = s;  // tolerance: sample times are sums of dt and round
    }
    // A tiny tolerance so a sample exactly at the end of the window (t - t0 == settle) counts despite rounding.
    mask[i] = (t_s - t0_s) >= record.settle_window_s - 1e-9;
  }
  return mask;
}

int CountSteady(const std::vector<bool>& mask) {
  return static_cast<int>(std::count(mask.begin(), mask.end(), true));
}

}  // namespace locobench::metrics
