#pragma once
// Lee & Hsu (1994), a level model (bed_model.hpp) without an impact law:
// at the impact level every hop takes off again at a fixed velocity,
// takeoff_speed_ratio u* at takeoff_angle above the bed, without spin.

#include <Eigen/Core>

#include "saltbed/bed/bed_model.hpp"

namespace saltbed {

// Lee & Hsu's take-off velocity (m/s).
Eigen::Vector2d lee_hsu_takeoff(const BedModelParameters& parameters, double shear_velocity);

}  // namespace saltbed
