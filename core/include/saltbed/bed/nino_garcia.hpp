#pragma once
// Nino & Garcia (1994), a level model (bed_model.hpp): no bed geometry. At
// the impact level the collision angle follows from the incidence angle and
// a point drawn uniformly on the vertical through the bed particle's
// centre, within the range in which the grain's straight incoming path
// strikes that particle and clears its upstream neighbour.

#include "saltbed/bed/level_contact.hpp"

namespace saltbed {

// A grain descends at incidence angle theta (rad, below the horizontal, in
// (0, pi/2]) along a straight path towards a bed particle; contact_distance
// is the sum of the radii R, spacing the distance to the upstream neighbour
// at the same elevation. The path crosses the vertical through the bed
// particle's centre at a height above it that zeta (in [0, 1]) places
// uniformly on its range: from the lowest at which the path clears the
// neighbour (zeta = 0) to the highest at which it still touches the
// particle, a graze (zeta = 1). Returns the grain centre at the first touch
// relative to the bed particle's centre (length R) and the collision angle
// of eq. 4.
LevelContact nino_garcia_contact(double theta, double zeta, double contact_distance,
                                 double spacing);

}  // namespace saltbed
