#include "terrains/png_export.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "common/error.h"

namespace locobench::terrains {
namespace {

std::string Label(double value_m) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.3f m", value_m);
  return buffer;
}

// Length of the scale bar: the largest of 0.5, 1, 2, 5, 10 m that fits in a quarter of the map.
double ScaleBarLength(double map_width_m) {
  double best = 0.1;
  for (double candidate : {0.2, 0.5, 1.0, 2.0, 5.0, 10.0, 20.0, 50.0})
    if (candidate <= 0.25 * map_width_m) best = candidate;
  return best;
}

}  // namespace

std::string EncodeHeightfieldPng(const Heightfield& hf, const PngOptions& options) {
  const double lo = hf.min_height_m();
  const double hi = hf.max_height_m();
  const double range = hi - lo > 1e-12 ? hi - lo : 1.0;
  // One pixel per sample, row 0 = largest y so that +y points up in the picture.
  cv::Mat gray(hf.ny(), hf.nx(), CV_8UC1);
  for (int iy = 0; iy < hf.ny(); ++iy)
    for (int ix = 0; ix < hf.nx(); ++ix)
      gray.at<unsigned char>(hf.ny() - 1 - iy, ix) =
          static_cast<unsigned char>(std::lround(255.0 * (hf.at(ix, iy) - lo) / range));
  const int longer = std::max(hf.nx(), hf.ny());
  double scale = 1.0;
  if (longer < options.min_map_pixels) scale = std::floor(static_cast<double>(options.min_map_pixels) / longer);
  if (longer > options.max_map_pixels) scale = static_cast<double>(options.max_map_pixels) / longer;
  cv::Mat scaled;
  cv::resize(gray, scaled, cv::Size(), scale, scale, scale >= 1.0 ? cv::INTER_NEAREST : cv::INTER_AREA);
  cv::Mat map;
  cv::applyColorMap(scaled, map, cv::COLORMAP_VIRIDIS);

  const int margin = 20, title_h = options.title.empty() ? 0 : 30, bar_w = 24, label_w = 90, bottom_h = 40;
  const int width = margin + map.cols + margin + bar_w + label_w;
  const int height = margin + title_h + map.rows + bottom_h;
  cv::Mat canvas(height, width, CV_8UC3, cv::Scalar(255, 255, 255));
  const int map_x = margin, map_y = margin + title_h;
  map.copyTo(canvas(cv::Rect(map_x, map_y, map.cols, map.rows)));
  const cv::Scalar black(0, 0, 0);
  const auto font = cv::FONT_HERSHEY_SIMPLEX;
  if (!options.title.empty()) cv::putText(canvas, options.title, {margin, margin + 18}, font, 0.55, black, 1, cv::LINE_AA);

  // Colour bar: top = max height.
  const int bar_x = map_x + map.cols + margin;
  cv::Mat ramp(map.rows, 1, CV_8UC1);
  for (int r = 0; r < map.rows; ++r)
    ramp.at<unsigned char>(r, 0) = static_cast<unsigned char>(std::lround(255.0 * (map.rows - 1 - r) / std::max(1, map.rows - 1)));
  cv::Mat ramp_wide, ramp_colour;
  cv::resize(ramp, ramp_wide, cv::Size(bar_w, map.rows), 0, 0, cv::INTER_NEAREST);
  cv::applyColorMap(ramp_wide, ramp_colour, cv::COLORMAP_VIRIDIS);
  ramp_colour.copyTo(canvas(cv::Rect(bar_x, map_y, bar_w, map.rows)));
  cv::rectangle(canvas, cv::Rect(bar_x, map_y, bar_w, map.rows), black, 1);
  for (int tick = 0; tick <= 4; ++tick) {
    const int y = map_y + static_cast<int>(std::lround((map.rows - 1) * tick / 4.0));
    const double value = hi - (hi - lo) * tick / 4.0;
    cv::line(canvas, {bar_x + bar_w, y}, {bar_x + bar_w + 4, y}, black, 1);
    cv::putText(canvas, Label(value), {bar_x + bar_w + 6, y + 5}, font, 0.4, black, 1, cv::LINE_AA);
  }

  // Length scale bar under the map.
  const double pixels_per_m = map.cols / hf.size_m().x();
  const double bar_m = ScaleBarLength(hf.size_m().x());
  const int bar_px = static_cast<int>(std::lround(bar_m * pixels_per_m));
  const int sy = map_y + map.rows + 20;
  cv::line(canvas, {map_x, sy}, {map_x + bar_px, sy}, black, 3);
  char text[64];
  std::snprintf(text, sizeof(text), "%g m   (%.1f x %.1f m, cell %.3f m)", bar_m, hf.size_m().x(), hf.size_m().y(),
                hf.cell_size_m());
  cv::putText(canvas, text, {map_x + bar_px + 8, sy + 5}, font, 0.45, black, 1, cv::LINE_AA);

  std::vector<unsigned char> png;
  LOCO_DEMAND(cv::imencode(".png", canvas, png), "OpenCV could not encode a PNG");
  return std::string(png.begin(), png.end());
}

}  // namespace locobench::terrains
