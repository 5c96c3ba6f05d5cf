#include "policies/neural/packed_matrix.h"

#include <algorithm>
#include <cstring>

#include "common/error.h"
#include "policies/neural/simd.h"

namespace locobench::policies::neural {
namespace {

constexpr int kLanes = kVec8Lanes;
constexpr int kAccumulators = 8;  // FMA latency 4 × 2 ports: eight independent sums keep both ports busy

// acc[v] += xk · w[8v .. 8v+7].
template <int kVectors>
[[gnu::always_inline]] inline void MultiplyAdd(float xk, const float* w, Vec8* acc) {
  for (int v = 0; v < kVectors; ++v) {
    Vec8 wv;
    std::memcpy(&wv, w + v * kLanes, sizeof(wv));
    acc[v] += xk * wv;
  }
}

// One panel of kVectors·8 columns. Narrow panels split K into kAccumulators/kVectors interleaved partial sums so there
// are still eight chains in flight; the partial sums are added in a fixed order at the end.
template <int kVectors>
[[gnu::always_inline]] inline void PanelProduct(const float* x, const float* panel, std::int64_t k_size,
                                                const float* bias, std::int64_t valid, float* y) {
  constexpr int kSplits = kAccumulators / kVectors;
  constexpr int kWidth = kVectors * kLanes;
  Vec8 acc[kSplits][kVectors] = {};
  std::int64_t k = 0;
  for (; k + kSplits <= k_size; k += kSplits) {
    for (int s = 0; s < kSplits; ++s) {
      const float xk = x[k + s];
      const float* w = panel + (k + s) * kWidth;
      MultiplyAdd<kVectors>(xk, w, acc[s]);
    }
  }
  for (; k < k_size; ++k) {
    const float xk = x[k];
    const float* w = panel + k * kWidth;
    MultiplyAdd<kVectors>(xk, w, acc[0]);
  }
  for (int s = 1; s < kSplits; ++s) {
    for (int v = 0; v < kVectors; ++v) acc[0][v] += acc[s][v];
  }
  float out[kWidth];
  std::memcpy(out, acc[0], sizeof(out));
  for (std::int64_t j = 0; j < valid; ++j) y[j] = bias != nullptr ? out[j] + bias[j] : out[j];
}

LOCOBENCH_CPU_CLONES
void RowProduct(const float* x, const float* data, const std::int64_t* widths, std::int64_t panels, std::int64_t k_size,
                std::int64_t n_size, const float* bias, float* y) {
  std::int64_t col = 0;
  for (std::int64_t p = 0; p < panels; ++p) {
    const std::int64_t width = widths[p];
    const std::int64_t valid = std::min(width, n_size - col);
    const float* panel_bias = bias != nullptr ? bias + col : nullptr;
    if (width == 64) PanelProduct<8>(x, data, k_size, panel_bias, valid, y + col);
    if (width == 32) PanelProduct<4>(x, data, k_size, panel_bias, valid, y + col);
    if (width == 16) PanelProduct<2>(x, data, k_size, panel_bias, valid, y + col);
    data += width * k_size;
    col += width;
  }
}

}  // namespace

PackedMatrix::PackedMatrix(const float* b, std::int64_t k_size, std::int64_t n_size, std::int64_t k_stride,
                           std::int64_t n_stride)
    : k_(k_size), n_(n_size) {
  LOCO_DEMAND(k_size > 0 && n_size > 0, "PackedMatrix needs a non-empty matrix");
  std::int64_t remaining = (n_size + 15) / 16 * 16;
  while (remaining > 0) {
    const std::int64_t width = remaining >= 64 ? 64 : remaining >= 32 ? 32 : 16;
    panel_widths_.push_back(width);
    remaining -= width;
  }
  data_.assign(static_cast<size_t>((n_size + 15) / 16 * 16 * k_size), 0.0f);
  std::int64_t col = 0;
  float* out = data_.data();
  for (const std::int64_t width : panel_widths_) {
    for (std::int64_t k = 0; k < k_size; ++k) {
      for (std::int64_t j = 0; j < width && col + j < n_size; ++j) out[k * width + j] = b[k * k_stride + (col + j) * n_stride];
    }
    out += width * k_size;
    col += width;
  }
}

void PackedMatrix::Multiply(const float* a, std::int64_t m, const float* bias, float* y) const {
  for (std::int64_t r = 0; r < m; ++r) {
    RowProduct(a + r * k_, data_.data(), panel_widths_.data(), static_cast<std::int64_t>(panel_widths_.size()), k_, n_,
               bias, y + r * n_);
  }
}

}  // namespace locobench::policies::neural
