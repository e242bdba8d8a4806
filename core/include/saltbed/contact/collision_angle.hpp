#pragma once
// Eq. 4 of the paper, once for every caller: the collision angle
//   alpha = arctg((x_b - x) / (y - y_b)),
// the angle of the contact normal n from the vertical, positive when the
// bed sphere lies downstream of the grain.

#include <Eigen/Core>

#include <cmath>

namespace saltbed {

// alpha (rad) of a grain whose centre lies `offset` = (x - x_b, y - y_b)
// from the bed sphere's centre. As atan2, so that y = y_b (alpha = +-90
// degrees) is defined, and coincident centres (never a real contact) give 0
// instead of a NaN. (-offset.x() is bit for bit x_b - x.)
inline double collision_angle(const Eigen::Vector2d& offset) {
  return std::atan2(-offset.x(), offset.y());
}

}  // namespace saltbed
