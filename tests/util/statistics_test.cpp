#include "core/util/statistics.h"

#include <gtest/gtest.h>

namespace triact {
namespace {

TEST(Statistics, UpperMedianOfOddAndEvenCountsAndOfOutliers) {
  EXPECT_EQ(upperMedian(std::vector<int>{7}), 7);
  EXPECT_EQ(upperMedian(std::vector<int>{9, 1, 5}), 5);
  EXPECT_EQ(upperMedian(std::vector<int>{4, 1, 3, 2}), 3);  // the upper of the two middle values
  // One wild value does not move it, unlike the mean.
  EXPECT_DOUBLE_EQ(upperMedian(std::vector<double>{10.0, 11.0, 1e6, 9.0, 10.5}), 10.5);
  const std::vector<float> kept{3.f, 1.f, 2.f};
  EXPECT_FLOAT_EQ(upperMedian(kept), 2.f);
  EXPECT_EQ(kept, (std::vector<float>{3.f, 1.f, 2.f}));  // the caller's values are not reordered
}

}  // namespace
}  // namespace triact
