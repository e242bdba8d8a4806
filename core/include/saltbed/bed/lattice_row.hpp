#pragma once
// Sekine & Kikkawa (1992), reduced to 2D, a sphere bed (bed_model.hpp):
// equal spheres of diameter d_b = bed.mean_diameter at x_i = x_0 + i d_b
// (their cubic packing, the grain moving in the plane of one row),
// elevations Gaussian with the paper's sigma_y. The bed is fixed along the
// whole path of a trajectory: the elevation of sphere i is a pure function
// of (seed, trajectory, i), so every section of a trajectory sees the same
// row, and the lattice origin x_0 is uniform on [0, d_b) per trajectory or
// fixed (bed.lattice_origin).

#include <cstdint>
#include <optional>

#include "saltbed/bed/bed_parameters.hpp"
#include "saltbed/sphere.hpp"

namespace saltbed {

// Sphere i for lattice origin x0 and elevation deviate z (standard normal):
// centre (x0 + i d_b, z sigma_y), radius d_b / 2.
Sphere lattice_sphere(std::int64_t i, double x0, double elevation_deviate,
                      const BedParameters& bed);

// The row of one trajectory, read from the first sphere at or upstream of
// an x onwards: its random numbers come from the streams (seed,
// LatticeOrigin, trajectory) and (seed, LatticeElevations, trajectory, i).
class LatticeRow {
 public:
  LatticeRow(const BedParameters& bed, std::optional<double> origin, std::uint64_t seed,
             std::uint64_t trajectory, double at_or_downstream_of_first);

  // Centre x of the sphere the first next() returns.
  double first_x() const { return first_x_; }
  // The next sphere downstream.
  Sphere next();

 private:
  BedParameters bed_;
  double origin_ = 0.0;
  std::uint64_t seed_ = 0;
  std::uint64_t trajectory_ = 0;
  std::int64_t next_index_ = 0;
  double first_x_ = 0.0;
};

}  // namespace saltbed
