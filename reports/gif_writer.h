// An animated GIF (GIF89a) writer: OpenCV 4.6's FFmpeg writer cannot encode GIF (it offers the codec only yuv420p
// frames), and Debian's libgif-dev decodes well but leaves colour quantisation to the caller; the format itself is
// small enough to write here. Frames are mapped to one fixed 6 × 7 × 6 colour cube (252 colours, nearest colour,
// no dithering), LZW-coded with the standard variable code width (3 to 12 bits) and a clear code when the table
// fills. The file loops forever.
#pragma once

#include <cstdint>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace locobench::reports {

class GifWriter {
 public:
  // frame_delay_s: time each frame is shown (GIF counts in hundredths of a second).
  GifWriter(cv::Size size, double frame_delay_s);
  // A BGR frame of the writer's size.
  void Add(const cv::Mat& bgr);
  // The whole file.
  std::string Finish() const;

 private:
  cv::Size size_;
  int delay_cs_;
  std::string body_;
};

}  // namespace locobench::reports
