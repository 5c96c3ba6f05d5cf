#include "reports/episode_video.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <vector>

#include "common/error.h"
#include "common/output_file.h"
#include "metrics/base_frames.h"
#include "metrics/foot_contact.h"
#include "reports/gif_writer.h"
#include "robots/kinematics.h"

namespace locobench::reports {
namespace {

// A pinhole camera at eye looking at target, z up.
class Camera {
 public:
  Camera(const Eigen::Vector3d& eye, const Eigen::Vector3d& target, double focal_px, cv::Size size)
      : eye_(eye), focal_px_(focal_px), centre_(size.width / 2.0, size.height / 2.0) {
    forward_ = (target - eye).normalized();
    right_ = forward_.cross(Eigen::Vector3d::UnitZ()).normalized();
    up_ = right_.cross(forward_);
  }
  double Depth(const Eigen::Vector3d& p_W) const { return (p_W - eye_).dot(forward_); }
  // Pixel of a point at least 5 cm in front of the camera; nullopt behind it.
  std::optional<cv::Point2d> Project(const Eigen::Vector3d& p_W) const {
    const Eigen::Vector3d d = p_W - eye_;
    const double z = d.dot(forward_);
    if (z < 0.05) return std::nullopt;
    return cv::Point2d(centre_.x + focal_px_ * d.dot(right_) / z, centre_.y - focal_px_ * d.dot(up_) / z);
  }
  double focal_px() const { return focal_px_; }

 private:
  Eigen::Vector3d eye_, forward_, right_, up_;
  double focal_px_;
  cv::Point2d centre_;
};

// Ground height for drawing: bilinear in the grid (cells centred on samples), clamped at its edges; 0 without one.
double HeightAt(const std::optional<HeightGrid>& grid, double x, double y) {
  if (!grid || grid->nx < 1 || grid->ny < 1) return 0.0;
  const double fx = std::clamp((x - grid->origin_W.x()) / grid->cell_m - 0.5, 0.0, grid->nx - 1.0);
  const double fy = std::clamp((y - grid->origin_W.y()) / grid->cell_m - 0.5, 0.0, grid->ny - 1.0);
  const int ix = std::min(static_cast<int>(fx), std::max(0, grid->nx - 2));
  const int iy = std::min(static_cast<int>(fy), std::max(0, grid->ny - 2));
  const int jx = std::min(ix + 1, grid->nx - 1), jy = std::min(iy + 1, grid->ny - 1);
  const double ax = fx - ix, ay = fy - iy;
  return (1 - ay) * ((1 - ax) * grid->At(ix, iy) + ax * grid->At(jx, iy)) +
         ay * ((1 - ax) * grid->At(ix, jy) + ax * grid->At(jx, jy));
}

cv::Point ToInt(const cv::Point2d& p) {
  return {static_cast<int>(std::lround(p.x)), static_cast<int>(std::lround(p.y))};
}

// The ground within kHalfSpanM of the base as quads of kQuadM, far ones first (painter's order), each shaded by
// how much it faces the light; on the flat plane a checkerboard shows the motion.
void DrawGround(cv::Mat& img, const Camera& camera, const std::optional<HeightGrid>& grid,
                const Eigen::Vector2d& centre_xy) {
  constexpr double kHalfSpanM = 4.0;
  const double quad_m = grid ? std::max(0.05, std::min(0.2, grid->cell_m)) : 0.5;
  const Eigen::Vector3d light = Eigen::Vector3d(-0.4, -0.3, 1.0).normalized();
  struct Quad {
    double depth;
    std::vector<cv::Point> corners;
    cv::Scalar color;
  };
  std::vector<Quad> quads;
  const double x0 = std::floor((centre_xy.x() - kHalfSpanM) / quad_m) * quad_m;
  const double y0 = std::floor((centre_xy.y() - kHalfSpanM) / quad_m) * quad_m;
  const int n = static_cast<int>(std::ceil(2 * kHalfSpanM / quad_m));
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const double x = x0 + i * quad_m, y = y0 + j * quad_m;
      const Eigen::Vector3d c[4] = {{x, y, HeightAt(grid, x, y)},
                                    {x + quad_m, y, HeightAt(grid, x + quad_m, y)},
                                    {x + quad_m, y + quad_m, HeightAt(grid, x + quad_m, y + quad_m)},
                                    {x, y + quad_m, HeightAt(grid, x, y + quad_m)}};
      Quad q;
      bool visible = true;
      for (const Eigen::Vector3d& p : c) {
        const auto px = camera.Project(p);
        if (!px) visible = false;
        if (px) q.corners.push_back(ToInt(*px));
      }
      if (!visible) continue;
      const Eigen::Vector3d normal = (c[2] - c[0]).cross(c[3] - c[1]).normalized();
      const double shade = 0.45 + 0.55 * std::max(0.0, normal.dot(light));
      const bool dark = (static_cast<long>(std::floor(x / quad_m)) + static_cast<long>(std::floor(y / quad_m))) % 2;
      const cv::Scalar base =
          grid ? cv::Scalar(200, 185, 165) : (dark ? cv::Scalar(150, 140, 125) : cv::Scalar(205, 195, 180));
      q.color = base * shade;
      q.depth = camera.Depth((c[0] + c[2]) / 2);
      quads.push_back(std::move(q));
    }
  }
  std::sort(quads.begin(), quads.end(), [](const Quad& a, const Quad& b) { return a.depth > b.depth; });
  for (const Quad& q : quads) cv::fillConvexPoly(img, q.corners, q.color, cv::LINE_AA);
}

void DrawRobot(cv::Mat& img, const Camera& camera, const robots::RobotModel& robot, const metrics::EpisodeSample& s) {
  const cv::Scalar kBody(40, 110, 230), kLeg(30, 60, 140), kContact(30, 30, 220), kSwing(245, 245, 245);
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  X_WB.linear() = s.state.R_WB.toRotationMatrix();
  X_WB.translation() = s.state.p_WB;
  const std::vector<Eigen::Isometry3d> X_WL = robots::ComputeLinkPoses(robot, X_WB, s.state.q);
  // The trunk: the base link's collision boxes, edge by edge.
  for (const robots::Geometry& g : robot.links()[0].collisions) {
    if (g.kind != robots::Geometry::Kind::kBox) continue;
    std::vector<std::optional<cv::Point2d>> corner;
    for (int k = 0; k < 8; ++k) {
      const Eigen::Vector3d half = g.box_size_m / 2;
      const Eigen::Vector3d p_G((k & 1 ? 1 : -1) * half.x(), (k & 2 ? 1 : -1) * half.y(), (k & 4 ? 1 : -1) * half.z());
      corner.push_back(camera.Project(X_WL[0] * g.X_LG * p_G));
    }
    for (int a = 0; a < 8; ++a) {
      for (int bit : {1, 2, 4}) {
        const int b = a | bit;
        if (b != a && corner[a] && corner[b])
          cv::line(img, ToInt(*corner[a]), ToInt(*corner[b]), kBody, 3, cv::LINE_AA);
      }
    }
  }
  // Legs: each link's origin joined to its parent's (not to the trunk's origin, which is inside the box), then the
  // foot.
  for (size_t l = 1; l < robot.links().size(); ++l) {
    const int parent = robot.links()[l].parent_link;
    if (parent == 0) continue;
    const auto a = camera.Project(X_WL[static_cast<size_t>(parent)].translation()),
               b = camera.Project(X_WL[l].translation());
    if (a && b) cv::line(img, ToInt(*a), ToInt(*b), kLeg, 4, cv::LINE_AA);
  }
  for (size_t f = 0; f < 4; ++f) {
    const robots::Frame& frame = robot.frames()[static_cast<size_t>(robot.foot_frame(static_cast<int>(f)))];
    const auto calf = camera.Project(X_WL[static_cast<size_t>(frame.link)].translation());
    const auto foot = camera.Project(s.state.p_WF[f]);
    if (!foot) continue;
    if (calf) cv::line(img, ToInt(*calf), ToInt(*foot), kLeg, 4, cv::LINE_AA);
    const int radius =
        std::max(3, static_cast<int>(camera.focal_px() * 0.025 / std::max(0.1, camera.Depth(s.state.p_WF[f]))));
    const bool contact = s.state.foot_normal_force_N[f] > metrics::kContactForceThresholdN;
    cv::circle(img, ToInt(*foot), radius, contact ? kContact : kSwing, cv::FILLED, cv::LINE_AA);
    cv::circle(img, ToInt(*foot), radius, cv::Scalar(20, 20, 20), 1, cv::LINE_AA);
  }
}

std::string Extension(const std::string& path) { return std::filesystem::path(path).extension().string(); }

}  // namespace

void CheckVideoPath(const std::string& path) {
  const std::string ext = Extension(path);
  if (ext != ".mp4" && ext != ".avi" && ext != ".gif") {
    throw InputError(path, "", "a video must end in .mp4, .avi or .gif");
  }
}

void WriteEpisodeVideo(const metrics::EpisodeRecord& record, const robots::RobotModel& robot,
                       const std::optional<HeightGrid>& terrain, const std::string& path, const VideoOptions& options) {
  CheckVideoPath(path);
  if (record.samples.empty()) throw InputError(path, "", "the episode has no samples to draw");
  const std::string ext = Extension(path);
  const cv::Size size(options.width_px, options.height_px);
  // GIF: half the size (a GIF frame is 8-bit indices, LZW-coded; full size would be tens of MB).
  const cv::Size gif_size(size.width / 2, size.height / 2);
  // Written beside the target, then renamed: a failed run leaves no half video under the name.
  const std::string temporary = path + ".partial" + ext;
  std::optional<cv::VideoWriter> writer;
  std::optional<GifWriter> gif;
  if (ext == ".gif") {
    gif.emplace(gif_size, 1.0 / options.rate_hz);
  } else {
    const int fourcc =
        ext == ".mp4" ? cv::VideoWriter::fourcc('m', 'p', '4', 'v') : cv::VideoWriter::fourcc('M', 'J', 'P', 'G');
    writer.emplace(temporary, cv::CAP_FFMPEG, fourcc, options.rate_hz, size);
    if (!writer->isOpened()) throw InputError(path, "", "the video encoder cannot write this file");
  }
  const size_t stride = std::max<size_t>(1, std::lround(1.0 / (options.rate_hz * record.control_dt_s)));
  // The camera's distance scales with the robot: about 8 nominal base heights behind and to the left, 3.5 up.
  const double scale = std::max(0.15, record.nominal_base_height_m);
  const Eigen::Vector3d offset = Eigen::Vector3d(-6.0, -5.0, 3.5) * scale;
  for (size_t i = 0; i < record.samples.size(); i += stride) {
    const metrics::EpisodeSample& s = record.samples[i];
    cv::Mat img(size, CV_8UC3, cv::Scalar(239, 231, 223));  // sky
    const Eigen::Vector3d target = s.state.p_WB;
    const Camera camera(target + offset, target, 0.9 * size.width, size);
    DrawGround(img, camera, terrain, s.state.p_WB.head<2>());
    DrawRobot(img, camera, robot, s);
    char text[160];
    const Eigen::Vector3d v_Y = metrics::BaseVelocityInYawFrame(s.state);
    std::snprintf(text, sizeof text, "t %.2f s   vx %.2f m/s (command %.2f)   yaw rate %.2f rad/s (command %.2f)",
                  s.state.time_s, v_Y.x(), s.command.vx_mps, metrics::BaseYawRate(s.state), s.command.yaw_rate_radps);
    cv::putText(img, text, {12, 26}, cv::FONT_HERSHEY_SIMPLEX, 0.6, cv::Scalar(30, 30, 30), 1, cv::LINE_AA);
    cv::putText(img, record.robot + "  (red feet: in contact)", {12, size.height - 14}, cv::FONT_HERSHEY_SIMPLEX, 0.5,
                cv::Scalar(30, 30, 30), 1, cv::LINE_AA);
    if (gif) {
      cv::Mat small;
      cv::resize(img, small, gif_size, 0, 0, cv::INTER_AREA);
      gif->Add(small);
    } else {
      writer->write(img);
    }
  }
  if (gif) {
    WriteFileAtomically(path, gif->Finish());
    return;
  }
  writer->release();
  std::error_code error;
  std::filesystem::rename(temporary, path, error);
  if (error) {
    std::filesystem::remove(temporary, error);
    throw InputError(path, "", "cannot move the video into place");
  }
}

VideoInfo InspectVideo(const std::string& path) {
  cv::VideoCapture capture(path, cv::CAP_FFMPEG);
  if (!capture.isOpened()) throw InputError(path, "", "missing or not a video this build can decode");
  VideoInfo info;
  cv::Mat frame, previous;
  double change = 0.0;
  while (capture.read(frame)) {
    ++info.frames;
    info.width_px = frame.cols;
    info.height_px = frame.rows;
    if (!previous.empty()) {
      cv::Mat diff;
      cv::absdiff(frame, previous, diff);
      const cv::Scalar m = cv::mean(diff);
      change += (m[0] + m[1] + m[2]) / 3.0;
    }
    frame.copyTo(previous);
  }
  if (info.frames > 1) info.mean_frame_change = change / (info.frames - 1);
  return info;
}

}  // namespace locobench::reports
