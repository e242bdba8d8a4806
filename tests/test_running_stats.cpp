// Tests of the online statistics accumulator.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "saltbed/ensemble/running_stats.hpp"

namespace saltbed {
namespace {

TEST(RunningStats, MatchesTwoPassFormulas) {
  const std::vector<double> values = {1.5, -2.0, 3.25, 7.0, 0.0, 2.5, -1.75};
  RunningStats stats;
  double sum = 0.0;
  for (double v : values) {
    stats.add(v);
    sum += v;
  }
  const double mean = sum / static_cast<double>(values.size());
  double squares = 0.0;
  for (double v : values) squares += (v - mean) * (v - mean);
  const double variance = squares / static_cast<double>(values.size() - 1);
  EXPECT_NEAR(stats.mean(), mean, 1e-15);
  EXPECT_NEAR(stats.variance(), variance, 1e-14);
  EXPECT_EQ(stats.min(), -2.0);
  EXPECT_EQ(stats.max(), 7.0);
  EXPECT_EQ(stats.count(), values.size());
}

TEST(RunningStats, MergeEqualsOneAccumulator) {
  RunningStats whole;
  RunningStats left;
  RunningStats right;
  for (int i = 0; i < 100; ++i) {
    const double v = std::sin(0.37 * i) * 10.0 + i * 0.01;
    whole.add(v);
    (i < 37 ? left : right).add(v);
  }
  left.merge(right);
  EXPECT_EQ(left.count(), whole.count());
  EXPECT_NEAR(left.mean(), whole.mean(), 1e-13);
  EXPECT_NEAR(left.variance(), whole.variance(), 1e-12);
  EXPECT_EQ(left.min(), whole.min());
  EXPECT_EQ(left.max(), whole.max());
}

TEST(RunningStats, UndefinedMomentsAreNaNNotGarbage) {
  RunningStats stats;
  EXPECT_TRUE(std::isnan(stats.mean()));
  stats.add(1.0);
  EXPECT_EQ(stats.mean(), 1.0);
  EXPECT_TRUE(std::isnan(stats.variance()));
}

}  // namespace
}  // namespace saltbed
