#pragma once
// Loukertchenko et al. (2002), a level model (bed_model.hpp): at the impact
// level, one bed particle of random (Gaussian, bed.sigma_r) diameter, its
// centre placed uniformly on a horizontal segment that starts where the
// grain's incoming path would just graze it; the collision's angle and
// height on the particle follow.

#include "saltbed/bed/bed_parameters.hpp"
#include "saltbed/bed/level_contact.hpp"

namespace saltbed {

// The collision for a grain of radius grain_radius descending at incidence
// theta (rad, in (0, pi/2]): the bed particle's radius
// r_b = r_mean + sigma_r r_mean z (z = radius_deviate, a standard normal;
// r_b > 0 is the caller's to ensure) and its centre uniform (zeta in
// [0, 1]) on a horizontal segment of length segment_length that starts
// where the straight incoming path just grazes it. The collision is the
// path's first touch: its angle, and its height above the particle's centre.
DrawnContact loukertchenko_contact(double theta, double radius_deviate, double zeta,
                                   double grain_radius, const BedParameters& bed,
                                   double segment_length);

}  // namespace saltbed
