// Sizes multiplied from numbers in input files (tensor dims, history × term size, tile cells, episode counts).
// A product that overflows is undefined behaviour in C++ and a silent wrap in practice ("-1294967251 values"), and
// one that fits can still be more memory than the machine has; each use states its limit and refuses beyond it.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

namespace locobench {

// The product of `factors`, or nullopt when a factor is negative or the product exceeds `limit` (overflow included).
// The empty product is 1.
std::optional<std::int64_t> CheckedProduct(const std::vector<std::int64_t>& factors, std::int64_t limit);

}  // namespace locobench
