// The parts of report.html that are not data: its style sheet and the replay viewer's script (a classic script over
// three.js's global THREE, which Chromium runs from file:// where it refuses ES-module imports and fetch).
//
// The viewer reads <script type="application/json" id="replay-data"> (reports/replay_data.h) and keeps what it shows
// on #replay as data attributes, for people's scripts and the browser test (tests/browser/):
//   data-first: the episode it opens on (set by the page); data-ready="1" once the first frame is drawn; data-episode
//   (index into the data's episodes); data-frame; data-time-s; data-base-pose: the base link's [x, y, z, qx, qy, qz,
//   qw] in the world; data-error on a failure.
#pragma once

namespace locobench::reports {

extern const char kReportStyle[];
extern const char kReplayViewerScript[];

}  // namespace locobench::reports
