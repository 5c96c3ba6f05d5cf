#include "common/checked_size.h"

#include <gtest/gtest.h>

namespace locobench {
namespace {

TEST(CheckedSizeTest, ProductsWithinTheLimitAndOverflowRefused) {
  EXPECT_EQ(CheckedProduct({}, 10), 1);
  EXPECT_EQ(CheckedProduct({3, 4, 5}, 60), 60);
  EXPECT_EQ(CheckedProduct({3, 4, 5}, 59), std::nullopt);
  EXPECT_EQ(CheckedProduct({4294967296, 4294967296}, INT64_MAX), std::nullopt);  // issue 16: 2^64 wrapped to 0
  EXPECT_EQ(CheckedProduct({-1, 2}, 100), std::nullopt);
  EXPECT_EQ(CheckedProduct({7, 0}, 1), 0);
}

}  // namespace
}  // namespace locobench
