// A constant matrix B (K × N) laid out for y = x·B at batch 1, the product that dominates an MLP policy's cost.
//
// B is cut into column panels of 64, 32 or 16 columns (N is zero-padded to a multiple of 16), each stored K × width
// contiguously. A panel's outputs then stay in eight 8-float registers for the whole pass over K: every weight is read
// once, from one sequential stream, and nothing else touches memory. The earlier row-update form re-read and re-wrote y
// for every four rows of B and ran at about half the speed (docs/policies.md, "Inference cost").
#pragma once

#include <cstdint>
#include <vector>

namespace locobench::policies::neural {

class PackedMatrix {
 public:
  PackedMatrix() = default;
  // Element (k, n) of B is b[k * k_stride + n * n_stride]: (N, 1) for row-major B, (1, K) for a transposed one.
  PackedMatrix(const float* b, std::int64_t k_size, std::int64_t n_size, std::int64_t k_stride, std::int64_t n_stride);

  bool empty() const { return data_.empty(); }
  std::int64_t k() const { return k_; }
  std::int64_t n() const { return n_; }

  // y (M × N, row-major) = a (M × K, row-major) · B, plus bias (N values) on every row when bias is not null.
  // The order of additions is fixed by the layout: results are deterministic for a given CPU clone.
  void Multiply(const float* a, std::int64_t m, const float* bias, float* y) const;

 private:
  std::int64_t k_ = 0, n_ = 0;
  std::vector<std::int64_t> panel_widths_;
  std::vector<float> data_;
};

}  // namespace locobench::policies::neural
