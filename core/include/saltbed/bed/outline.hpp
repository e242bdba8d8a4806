#pragma once
// The upper outline of a bed seen from above, computed exactly.
//
// A sphere is "seen from above" (paper section 2, Fig. 5) when some part of
// its upper semicircle y = y_c + sqrt(r^2 - (x - x_c)^2) is the highest
// surface point at that x. Its visible set is therefore its x-domain
// [x_c - r, x_c + r] intersected, for every other sphere b, with the set
// where its upper arc is at least as high as b's (or b is absent). Each of
// those sets is bounded by b's domain edges and the circles' intersection
// points, so it is an exact union of intervals: no sampling is involved.

#include <array>
#include <cstddef>
#include <span>
#include <vector>

#include "saltbed/sphere.hpp"

namespace saltbed {

struct Interval {
  double lo = 0.0;
  double hi = 0.0;
  double width() const { return hi - lo; }
};

// Most pieces a set can have. One neighbour leaves at most three pieces of
// a sphere's domain (a small sphere on the crest of a large one splits it
// in two; a crossing adds one); measured over 2 10^6 spheres at
// sigma_r = 0.3, no visible set had more than 2. Small, because the bed
// generator copies millions of these sets; exceeding it is reported.
inline constexpr std::size_t kMaxIntervals = 4;

// A sorted union of disjoint closed intervals on the x axis, stored inline
// (no heap memory: the bed generator makes millions of them).
class IntervalSet {
 public:
  IntervalSet() = default;
  explicit IntervalSet(Interval whole) { append(whole); }

  // Keeps only the points that are also in `other`.
  void intersect_with(const IntervalSet& other);
  // Total length of the set.
  double measure() const;
  bool empty() const { return count_ == 0; }
  std::span<const Interval> intervals() const { return {intervals_.data(), count_}; }

  // Appends an interval to the right of all present ones (merging a touching
  // one); used by the builders below, which produce intervals in order.
  // Throws LimitError past kMaxIntervals pieces.
  void append(Interval interval);

 private:
  std::array<Interval, kMaxIntervals> intervals_{};
  std::size_t count_ = 0;
};

// Height of the upper semicircle of `s` at x; x must lie in its domain.
double upper_arc(const Sphere& s, double x);

// The part of a's x-domain where a's upper arc is not below b's, or where b
// has no arc at all: the points of a that b does not hide.
IntervalSet unhidden_by(const Sphere& a, const Sphere& b);

// Below this width, relative to the sphere's radius, a visible set counts as
// empty. Neighbouring spheres touch, and the x of a tangency point comes out
// of a square root that turns 1e-16 rounding into about 1e-8 relative error;
// a visible sliver narrower than 1e-6 r cannot be told from a single point.
inline constexpr double kVisibleWidthTolerance = 1e-6;

// True when `visible` (a subset of s's domain) is wide enough to count.
bool is_visible(const IntervalSet& visible, const Sphere& s);

// The visible set of spheres[index] among all of `spheres` (for checks over a
// whole bed; the generator keeps the same sets incrementally).
IntervalSet visible_part(const std::vector<Sphere>& spheres, std::size_t index);

}  // namespace saltbed
