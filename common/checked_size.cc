#include "common/checked_size.h"

namespace locobench {

std::optional<std::int64_t> CheckedProduct(const std::vector<std::int64_t>& factors, std::int64_t limit) {
  std::int64_t product = 1;
  for (const std::int64_t factor : factors) {
    if (factor < 0) return std::nullopt;
    if (__builtin_mul_overflow(product, factor, &product)) return std::nullopt;
  }
  // Checked after the loop: a zero factor makes the product 0 even after a large partial one.
  if (product > limit) return std::nullopt;
  return product;
}

}  // namespace locobench
