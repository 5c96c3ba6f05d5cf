#include "terrains/heightfield.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>

#include "common/error.h"

namespace locobench::terrains {

Heightfield::Heightfield(int nx, int ny, double cell_size_m, Eigen::Vector2d p_W_origin_m,
                         std::vector<double> heights_m, std::shared_ptr<const StepGeometry> steps)
    : nx_(nx),
      ny_(ny),
      cell_size_m_(cell_size_m),
      p_W_origin_m_(p_W_origin_m),
      heights_m_(std::move(heights_m)),
      steps_(std::move(steps)) {
  LOCO_DEMAND(nx_ >= 2 && ny_ >= 2, "a heightfield needs at least 2 x 2 samples, got " + std::to_string(nx_) + " x " +
                                        std::to_string(ny_));
  LOCO_DEMAND(cell_size_m_ > 0.0 && std::isfinite(cell_size_m_), "cell size must be positive");
  LOCO_DEMAND(heights_m_.size() == static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_),
              "heights size " + std::to_string(heights_m_.size()) + " != nx·ny");
  LOCO_DEMAND(std::all_of(heights_m_.begin(), heights_m_.end(), [](double h) { return std::isfinite(h); }),
              "non-finite height");
  const auto [lo, hi] = std::minmax_element(heights_m_.begin(), heights_m_.end());
  min_height_m_ = *lo;
  max_height_m_ = *hi;
}

double Heightfield::at(int ix, int iy) const {
  LOCO_DEMAND(ix >= 0 && ix < nx_ && iy >= 0 && iy < ny_, "sample index out of range");
  return heights_m_[static_cast<std::size_t>(iy) * nx_ + ix];
}

Eigen::Vector2d Heightfield::SamplePosition(int ix, int iy) const {
  return p_W_origin_m_ + cell_size_m_ * Eigen::Vector2d(ix, iy);
}

Eigen::Vector2d Heightfield::size_m() const { return cell_size_m_ * Eigen::Vector2d(nx_ - 1, ny_ - 1); }

Heightfield Heightfield::WithoutSteps() const { return Heightfield(nx_, ny_, cell_size_m_, p_W_origin_m_, heights_m_); }

double Heightfield::HeightAt(double x_m, double y_m) const {
  if (steps_) return steps_->HeightAt(x_m, y_m);
  // Continuous grid coordinates, clamped so that the border cell extends outward.
  const double gx = std::clamp((x_m - p_W_origin_m_.x()) / cell_size_m_, 0.0, static_cast<double>(nx_ - 1));
  const double gy = std::clamp((y_m - p_W_origin_m_.y()) / cell_size_m_, 0.0, static_cast<double>(ny_ - 1));
  const int ix = std::min(static_cast<int>(gx), nx_ - 2);
  const int iy = std::min(static_cast<int>(gy), ny_ - 2);
  const double u = gx - ix;
  const double v = gy - iy;
  const std::size_t i00 = static_cast<std::size_t>(iy) * nx_ + ix;
  const double h00 = heights_m_[i00];
  const double h10 = heights_m_[i00 + 1];
  const double h01 = heights_m_[i00 + nx_];
  const double h11 = heights_m_[i00 + nx_ + 1];
  // Bullet's default split: triangles (00, 01, 10) and (10, 01, 11), diagonal u + v = 1.
  if (u + v <= 1.0) return h00 + u * (h10 - h00) + v * (h01 - h00);
  return h11 + (1.0 - u) * (h01 - h11) + (1.0 - v) * (h10 - h11);
}

bool Heightfield::operator==(const Heightfield& other) const {
  return nx_ == other.nx_ && ny_ == other.ny_ &&
         std::memcmp(&cell_size_m_, &other.cell_size_m_, sizeof(double)) == 0 &&
         std::memcmp(p_W_origin_m_.data(), other.p_W_origin_m_.data(), 2 * sizeof(double)) == 0 &&
         std::memcmp(heights_m_.data(), other.heights_m_.data(), heights_m_.size() * sizeof(double)) == 0 &&
         (steps_ == nullptr) == (other.steps_ == nullptr) && (steps_ == nullptr || *steps_ == *other.steps_);
}

}  // namespace locobench::terrains
