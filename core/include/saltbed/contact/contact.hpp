#pragma once
// The first contact of a moving grain with a set of bed spheres (paper
// eq. 3): the earliest time at which the centre distance to some sphere
// falls to r + r_b while the grain approaches it.
//
// For each sphere the gap function g(t) = |x(t) - x_b|^2 - (r + r_b)^2 is
// searched in time order. On an interval of length h, g stays above the
// straight line through its end values minus M h^2 / 8, where M bounds |g''|
// (from the path's speed and acceleration bounds). Where that lower bound is
// positive there is provably no contact; elsewhere the interval is halved.
// A sign change is then located by TOMS 748 (Alefeld, Potra & Shi 1995;
// Boost.Math). So a shallow clip shorter than any sampling step is not
// missed, and an exact tangency (g touches 0 without changing sign) ends in
// a bounded number of halvings as a graze without impulse, never as a NaN.

#include <Eigen/Core>

#include <cstddef>
#include <optional>
#include <span>

#include "saltbed/contact/contact_geometry.hpp"
#include "saltbed/contact/path.hpp"
#include "saltbed/sphere.hpp"

namespace saltbed {

struct ContactOptions {
  // Intervals shorter than this fraction of the searched time span are not
  // halved further. A contact that would hide in one is a graze whose
  // penetration is below M h^2 / (16 (r + r_b)): with h = 1e-12 of the span
  // that is far below the rounding of the positions.
  double min_interval_fraction = 1e-12;
  // TOMS 748 iterations allowed for one root (it converges in fewer than
  // 20 for smooth g); reaching the bound is reported, not ignored.
  unsigned max_root_iterations = 100;
  // Relative precision of the contact time (bits of the mantissa). 45 bits
  // place the contact to about 3e-14 of the interval.
  int root_bits = 45;
  // A start closer than this to r + r_b (relative) counts as touching: the
  // restart just after an impact. Touching and separating is no contact.
  double touching_tolerance = 1e-9;
};

struct Contact {
  double time = 0.0;            // time of the contact on the path
  std::size_t sphere = 0;       // index into the spheres searched
  Eigen::Vector2d position;     // grain centre at the contact
  ContactGeometry geometry;
  // The grain already overlapped the sphere at the start of the search, and
  // was moving into it (the paper's trigger can start a section under a
  // grain that is already in contact): time is the start, and this is the
  // overlap depth r + r_b - d. An overlapped sphere the grain is leaving is
  // searched on from where the grain is clear of it, like a restart.
  double overlap_at_start = 0.0;
};

// The earliest contact on [t0, t1] of a grain of radius `grain_radius`
// moving along `path` with any of `spheres`, or none. Throws LimitError if a
// root cannot be located within ContactOptions::max_root_iterations.
std::optional<Contact> first_contact(const Path& path, double grain_radius,
                                     std::span<const Sphere> spheres, double t0, double t1,
                                     const ContactOptions& options = {});

}  // namespace saltbed
