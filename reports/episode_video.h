// A video of one episode (`locobench play --video`), drawn from its record with OpenCV and written with OpenCV's
// VideoWriter (FFmpeg: MPEG-4 Part 2 in .mp4, Motion JPEG in .avi) or as an animated GIF (reports/gif_writer.h,
// at half the size): a camera behind and to the left of the robot
// that follows its base, the terrain around it shaded by its slope, the robot as its trunk box and legs (link origin
// to link origin, posed by forward kinematics from the record's joint positions), and its feet as discs, filled red
// while in contact (normal force > 1 N), with the time and the commanded and measured forward speed written on it.
#pragma once

#include <optional>
#include <string>

#include "metrics/episode_record.h"
#include "reports/height_grid.h"
#include "robots/robot_model.h"

namespace locobench::reports {

struct VideoOptions {
  int width_px = 960;
  int height_px = 540;
  double rate_hz = 25.0;  // frames per second of episode time (played at the same rate: real time)
};

// Throws InputError(path, …) unless the path ends in .mp4, .avi or .gif: check before running the episode.
void CheckVideoPath(const std::string& path);

// Writes the video to `path` (.mp4, .avi or .gif). Throws InputError(path, …) for another extension or when the
// encoder cannot write it. terrain: the ground the episode walked on; empty for the flat plane.
void WriteEpisodeVideo(const metrics::EpisodeRecord& record, const robots::RobotModel& robot,
                       const std::optional<HeightGrid>& terrain, const std::string& path,
                       const VideoOptions& options = {});

// What a video file holds, read back through OpenCV: frames decoded, their size, and the mean absolute difference
// between consecutive frames (0–255; 0 for a still picture). Throws InputError when it cannot be opened.
struct VideoInfo {
  int frames = 0;
  int width_px = 0;
  int height_px = 0;
  double mean_frame_change = 0.0;
};
VideoInfo InspectVideo(const std::string& path);

}  // namespace locobench::reports
