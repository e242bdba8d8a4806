#include "saltbed/bed/outline.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <string>

#include "saltbed/error.hpp"

namespace saltbed {

void IntervalSet::append(Interval interval) {
  if (interval.hi <= interval.lo) return;
  if (count_ > 0 && interval.lo <= intervals_[count_ - 1].hi) {
    intervals_[count_ - 1].hi = std::max(intervals_[count_ - 1].hi, interval.hi);
    return;
  }
  if (count_ == kMaxIntervals) {
    throw LimitError("outline: a visible set has more than " + std::to_string(kMaxIntervals) +
                     " pieces (kMaxIntervals)");
  }
  intervals_[count_++] = interval;
}

void IntervalSet::intersect_with(const IntervalSet& other) {
  // Two-pointer sweep over both sorted lists; the result is never longer
  // than the two inputs together, and is built in a copy.
  IntervalSet result;
  std::size_t i = 0;
  std::size_t j = 0;
  while (i < count_ && j < other.count_) {
    const Interval& a = intervals_[i];
    const Interval& b = other.intervals_[j];
    const double lo = std::max(a.lo, b.lo);
    const double hi = std::min(a.hi, b.hi);
    if (hi > lo) result.append({lo, hi});
    if (a.hi < b.hi) {
      ++i;
    } else {
      ++j;
    }
  }
  *this = result;
}

double IntervalSet::measure() const {
  double total = 0.0;
  for (const Interval& interval : intervals()) total += interval.width();
  return total;
}

double upper_arc(const Sphere& s, double x) {
  const double dx = x - s.x;
  // Clamp the radicand: at the domain edges rounding can make it -1e-17.
  return s.y + std::sqrt(std::max(0.0, s.r * s.r - dx * dx));
}

namespace {

// x-coordinates of the intersection points of two circles, if any.
int circle_intersections(const Sphere& a, const Sphere& b, double xs[2]) {
  const double dx = b.x - a.x;
  const double dy = b.y - a.y;
  const double d2 = dx * dx + dy * dy;
  const double d = std::sqrt(d2);
  if (d == 0.0 || d > a.r + b.r || d < std::abs(a.r - b.r)) return 0;
  // Distance from a's centre, along the centre line, to the chord.
  const double along = (d2 + a.r * a.r - b.r * b.r) / (2.0 * d);
  const double half_chord = std::sqrt(std::max(0.0, a.r * a.r - along * along));
  const double mx = a.x + along * dx / d;
  xs[0] = mx - half_chord * dy / d;
  xs[1] = mx + half_chord * dy / d;
  return 2;
}

}  // namespace

IntervalSet unhidden_by(const Sphere& a, const Sphere& b) {
  const double lo = a.left();
  const double hi = a.right();
  // Where the answer can change: b's domain edges and the crossings of the
  // two circles. Between consecutive breakpoints the comparison of the two
  // arcs has one sign, so testing each piece's midpoint is exact.
  double points[6];
  int n = 0;
  points[n++] = lo;
  points[n++] = hi;
  if (b.left() > lo && b.left() < hi) points[n++] = b.left();
  if (b.right() > lo && b.right() < hi) points[n++] = b.right();
  double crossings[2];
  const int nc = circle_intersections(a, b, crossings);
  for (int k = 0; k < nc; ++k) {
    if (crossings[k] > lo && crossings[k] < hi) points[n++] = crossings[k];
  }
  // Insertion sort: at most six points (std::sort on a fixed array trips a
  // false -Warray-bounds in g++ 12).
  for (int k = 1; k < n; ++k) {
    for (int m = k; m > 0 && points[m - 1] > points[m]; --m) std::swap(points[m - 1], points[m]);
  }

  IntervalSet result;
  for (int k = 0; k + 1 < n; ++k) {
    const double p = points[k];
    const double q = points[k + 1];
    if (q <= p) continue;
    const double mid = 0.5 * (p + q);
    const bool b_absent = mid <= b.left() || mid >= b.right();
    if (b_absent || upper_arc(a, mid) >= upper_arc(b, mid)) result.append({p, q});
  }
  return result;
}

bool is_visible(const IntervalSet& visible, const Sphere& s) {
  return visible.measure() > kVisibleWidthTolerance * s.r;
}

IntervalSet visible_part(const std::vector<Sphere>& spheres, std::size_t index) {
  assert(index < spheres.size());
  const Sphere& s = spheres[index];
  IntervalSet visible(Interval{s.left(), s.right()});
  for (std::size_t k = 0; k < spheres.size(); ++k) {
    if (k == index) continue;
    const Sphere& other = spheres[k];
    if (other.right() <= s.left() || other.left() >= s.right()) continue;
    visible.intersect_with(unhidden_by(s, other));
  }
  return visible;
}

}  // namespace saltbed
