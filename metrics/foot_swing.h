// Swing-phase foot heights (the seed's Fig. 7 foot-end height; MuJoCo Playground's swing peak, locomotion/go1/joystick.py).
//
// h_f,i = p_WF,z − terrain_height_under_foot_m[f] at sample i: height of foot f's frame origin over the terrain
// directly under it [m] (the foot frame of robot.json, e.g. the Go1's foot-sphere centre, so a foot resting on the
// ground has h ≈ the sphere radius). A swing of foot f is a maximal run of samples without contact (foot_contact.h)
// that has a contact sample before and after it: lift-off and touchdown both recorded. Swings cut off by the start
// or end of the episode are not counted. All samples are used (a swing may straddle a settle window).
//
//   swing apex of one swing      = max over the swing of h_f,i                                       [m]
//   swing clearance of one swing = min of h_f,i over the swing's middle half (samples with index
//                                  floor(L/4) .. ceil(3L/4) − 1 of its L samples)                     [m]
//     Lift-off and touchdown are near 0 by definition; the middle half shows how close the foot came to the
//     terrain in flight: over a stair edge, where the terrain under the foot jumps up, clearance drops.
//   swing_apex_height_m (foot f) = mean over f's swings of the apex; kAllFeet: mean over all feet's swings   [m]
//   foot_clearance_m    (foot f) = mean over f's swings of the clearance; kAllFeet likewise                 [m]
// No complete swing: missing, status "no complete swing".
#pragma once

#include <vector>

#include "metrics/episode_record.h"
#include "metrics/metric_value.h"

namespace locobench::metrics {

struct Swing {
  int foot = 0;
  size_t begin = 0;  // first airborne sample
  size_t end = 0;    // one past the last airborne sample (the touchdown sample)
  double apex_m = 0.0;
  double clearance_m = 0.0;
};

// Complete swings of one foot (0..3), in time order.
std::vector<Swing> FindSwings(const EpisodeRecord& record, int foot);

// Height of foot f over the terrain under it at one sample [m].
double FootHeightOverTerrainM(const EpisodeSample& sample, int foot);

MetricValue SwingApexHeightM(const EpisodeRecord& record, int foot);
MetricValue FootClearanceM(const EpisodeRecord& record, int foot);

}  // namespace locobench::metrics
