#include "train/command_sampler.h"

#include <cmath>

#include "common/error.h"

namespace locobench::train {
namespace {

double Draw(const Range& r, Rng* rng) {
  LOCO_DEMAND(r.lo <= r.hi, "command range with lo > hi");
  return r.lo == r.hi ? r.lo : rng->Uniform(r.lo, r.hi);
}

}  // namespace

LocomotionCommand SampleCommand(const CommandRanges& ranges, Rng* rng) {
  LOCO_DEMAND(!ranges.gaits.empty(), "no gait to sample");
  LocomotionCommand c;
  c.velocity.vx_mps = Draw(ranges.vx_mps, rng);
  c.velocity.vy_mps = Draw(ranges.vy_mps, rng);
  c.velocity.yaw_rate_radps = Draw(ranges.yaw_rate_radps, rng);
  const auto gait_index = rng->UniformInt(0, static_cast<std::int64_t>(ranges.gaits.size()) - 1);
  c.gait.phase_offsets = policies::GaitPhaseOffsets(ranges.gaits[static_cast<size_t>(gait_index)]);
  c.gait.frequency_hz = Draw(ranges.frequency_hz, rng);
  c.gait.stance_ratio = Draw(ranges.stance_ratio, rng);
  c.gait.body_height_m = ranges.nominal_body_height_m + Draw(ranges.body_height_offset_m, rng);
  c.gait.swing_height_m = Draw(ranges.swing_height_m, rng);
  if (ranges.heading_command) {
    c.heading_rad = Draw(ranges.heading_rad, rng);
    if (ranges.heading_probability < 1.0 && rng->Uniform(0.0, 1.0) >= ranges.heading_probability) c.heading_rad.reset();
  }
  return c;
}

bool IsResampleStep(int control_step, double control_dt_s, double resample_interval_s) {
  LOCO_DEMAND(control_dt_s > 0.0 && resample_interval_s > 0.0, "resampling needs positive times");
  const int interval = static_cast<int>(std::lround(resample_interval_s / control_dt_s));
  return control_step > 0 && interval > 0 && control_step % interval == 0;
}

}  // namespace locobench::train
