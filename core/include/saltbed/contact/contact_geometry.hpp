#pragma once
// The paper's C-tau-n frame of a contact (Fig. 7), computed once for the
// contact search, the impulse law and every drawing of it.

#include <Eigen/Core>

#include "saltbed/sphere.hpp"

namespace saltbed {

struct ContactGeometry {
  Eigen::Vector2d normal = Eigen::Vector2d::Zero();         // n: bed centre -> grain centre
  Eigen::Vector2d tangent = Eigen::Vector2d::Zero();        // tau = (n_y, -n_x)
  Eigen::Vector2d contact_point = Eigen::Vector2d::Zero();  // C = grain centre - r n
  double alpha = 0.0;  // eq. 4: arctg((x_b - x) / (y - y_b)), as atan2 (rad)
};

// The frame of a grain of radius r centred at `grain` touching `bed`. n is
// the unit offset of the centres (from alpha when they coincide, never a
// real contact); tau is n turned clockwise by 90 degrees, with -0.0
// components written as 0.0 so that a flat contact's frame prints clean.
ContactGeometry contact_geometry(const Eigen::Vector2d& grain, double grain_radius,
                                 const Sphere& bed);

}  // namespace saltbed
