#pragma once
// The level models' collision geometry (bed_model.hpp): a grain descends
// along a straight path onto a bed particle that is not built as part of a
// bed, only implied by where the grain touches it.

#include <Eigen/Core>

namespace saltbed {

// A collision without a bed: where the grain's centre is relative to the
// bed particle's centre at the first touch, and the collision angle.
struct LevelContact {
  Eigen::Vector2d offset = Eigen::Vector2d::Zero();  // grain centre - bed particle centre
  double alpha = 0.0;  // rad, eq. 4: atan((x_b - x) / (y - y_b))
};

// A drawn collision: its contact and the radius of the bed particle struck.
struct DrawnContact {
  LevelContact contact;  // offset: grain centre - particle centre
  double bed_radius = 0.0;
};

// The first touch of a straight path with a bed particle: the grain
// centre relative to the particle's centre when its path, descending at
// incidence theta, passes the centre at signed distance b (on the upper
// side; |b| <= R = contact_distance).
LevelContact straight_path_contact(double theta, double b, double contact_distance);

}  // namespace saltbed
