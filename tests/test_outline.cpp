// Tests of the exact upper outline: visible parts of circles seen from above.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "saltbed/bed/outline.hpp"

namespace saltbed {
namespace {

// Breakpoints come from square roots of exact inputs: 1e-12 is rounding.
constexpr double kGeometryTolerance = 1e-12;

TEST(Outline, UpperArcIsTheCircle) {
  const Sphere s{1.0, 2.0, 0.5};
  EXPECT_DOUBLE_EQ(upper_arc(s, 1.0), 2.5);
  EXPECT_NEAR(upper_arc(s, 1.3), 2.0 + 0.4, kGeometryTolerance);
  EXPECT_DOUBLE_EQ(upper_arc(s, 1.5), 2.0);
}

TEST(Outline, DistantSphereHidesNothing) {
  const Sphere a{0.0, 0.0, 0.5};
  const Sphere b{3.0, 10.0, 0.5};
  const IntervalSet set = unhidden_by(a, b);
  ASSERT_EQ(set.intervals().size(), 1u);
  EXPECT_DOUBLE_EQ(set.intervals()[0].lo, -0.5);
  EXPECT_DOUBLE_EQ(set.intervals()[0].hi, 0.5);
}

TEST(Outline, EqualSpheresAtOneHeightSplitAtTheMidpoint) {
  // Overlapping equal circles at the same height: each is on top on its own
  // side of the midpoint x = 0.3.
  const Sphere a{0.0, 0.0, 0.5};
  const Sphere b{0.6, 0.0, 0.5};
  const IntervalSet set = unhidden_by(a, b);
  ASSERT_EQ(set.intervals().size(), 1u);
  EXPECT_NEAR(set.intervals()[0].lo, -0.5, kGeometryTolerance);
  EXPECT_NEAR(set.intervals()[0].hi, 0.3, kGeometryTolerance);
}

TEST(Outline, HighLargeSphereHidesASmallOneBelowIt) {
  const Sphere small{0.0, 0.0, 0.2};
  const Sphere large{0.1, 0.8, 1.0};
  EXPECT_TRUE(unhidden_by(small, large).empty());
}

TEST(Outline, SmallSphereOnTopHidesOnlyTheMiddleOfALargeOne) {
  // A small circle resting on top of a large one covers its crest: the large
  // one stays visible on both flanks, as two intervals.
  const Sphere large{0.0, 0.0, 1.0};
  const Sphere small{0.0, 1.2, 0.2};
  const IntervalSet set = unhidden_by(large, small);
  ASSERT_EQ(set.intervals().size(), 2u);
  EXPECT_NEAR(set.intervals()[0].lo, -1.0, kGeometryTolerance);
  EXPECT_NEAR(set.intervals()[1].hi, 1.0, kGeometryTolerance);
  EXPECT_LT(set.intervals()[0].hi, 0.0);
  EXPECT_GT(set.intervals()[1].lo, 0.0);
}

TEST(Outline, IntersectionOfIntervalSets) {
  IntervalSet a(Interval{0.0, 10.0});
  IntervalSet b;
  b.append({1.0, 2.0});
  b.append({3.0, 4.0});
  b.append({9.5, 12.0});
  a.intersect_with(b);
  ASSERT_EQ(a.intervals().size(), 3u);
  EXPECT_DOUBLE_EQ(a.measure(), 1.0 + 1.0 + 0.5);
}

TEST(Outline, VisiblePartOfTheMiddleOfThreeSpheres) {
  // A low small sphere between two touching high ones is hidden; raise it
  // and it shows.
  const std::vector<Sphere> hidden = {{0.0, 0.5, 0.5}, {0.5, -0.2, 0.2}, {1.0, 0.5, 0.5}};
  EXPECT_FALSE(is_visible(visible_part(hidden, 1), hidden[1]));
  const std::vector<Sphere> shown = {{0.0, 0.0, 0.5}, {0.9, 0.4, 0.5}, {1.8, 0.0, 0.5}};
  EXPECT_TRUE(is_visible(visible_part(shown, 1), shown[1]));
  EXPECT_TRUE(is_visible(visible_part(shown, 0), shown[0]));
}

}  // namespace
}  // namespace saltbed
