#include "saltbed/bed/lattice_row.hpp"

#include <cmath>

#include "saltbed/random_stream.hpp"

namespace saltbed {

Sphere lattice_sphere(std::int64_t i, double x0, double elevation_deviate,
                      const BedParameters& bed) {
  return {x0 + static_cast<double>(i) * bed.mean_diameter, elevation_deviate * bed.elevation_sd(),
          bed.mean_radius()};
}

namespace {

double row_origin(const BedParameters& bed, std::optional<double> origin, std::uint64_t seed,
                  std::uint64_t trajectory) {
  if (origin) return *origin;
  RandomStream stream(seed, StreamPurpose::LatticeOrigin, trajectory, 0);
  return stream.next_uniform() * bed.mean_diameter;
}

}  // namespace

LatticeRow::LatticeRow(const BedParameters& bed, std::optional<double> origin,
                       std::uint64_t seed, std::uint64_t trajectory,
                       double at_or_downstream_of_first)
    : bed_(bed),
      origin_(row_origin(bed, origin, seed, trajectory)),
      seed_(seed),
      trajectory_(trajectory) {
  const double d = bed.mean_diameter;
  next_index_ = static_cast<std::int64_t>(std::floor((at_or_downstream_of_first - origin_) / d));
  first_x_ = origin_ + static_cast<double>(next_index_) * d;
}

Sphere LatticeRow::next() {
  RandomStream stream(seed_, StreamPurpose::LatticeElevations, trajectory_,
                      static_cast<std::uint64_t>(next_index_));
  const Sphere sphere = lattice_sphere(next_index_, origin_, stream.next_normal(), bed_);
  ++next_index_;
  return sphere;
}

}  // namespace saltbed
