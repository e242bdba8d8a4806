#pragma once
// Measurements that compare the local section with a long pre-built bed:
// the density of sphere centres around the grain, and the statistics of
// first contacts. They back the choice of the default section start
// (docs/section.md) and its tests.

#include <cstdint>
#include <vector>

#include "saltbed/bed/bed_parameters.hpp"
#include "saltbed/ensemble/running_stats.hpp"
#include "saltbed/section/section.hpp"

namespace saltbed {

// Density of centres (per unit length) in bins of x relative to the grain.
struct DensityProfile {
  std::vector<double> x;               // bin centres relative to the grain (bed length unit)
  std::vector<double> density;         // centres per unit length
  std::vector<double> standard_error;  // of density, from independent samples
};

struct DensityStudy {
  double half_width = 3.0;  // profile over [-half_width, half_width] (bed length unit)
  std::size_t bins = 60;
  std::uint64_t samples = 100000;  // sections, or random points on long beds
  std::uint64_t seed = 1;
  unsigned threads = 0;
};

// Sections built with anchor x = 0: where their centres fall.
DensityProfile section_centre_density(const SectionParameters& parameters,
                                      const DensityStudy& study);

// Long beds (each of `bed_spheres` spheres) seen from uniformly random points.
DensityProfile long_bed_centre_density(const BedParameters& bed, std::uint64_t bed_spheres,
                                       const DensityStudy& study);

// Statistics of the first contact of straight descending paths.
struct ContactStatistics {
  RunningStats contact_height;  // y of the contact point (bed length unit)
  RunningStats alpha;           // collision angle, eq. 4 (rad)
  RunningStats bed_radius;      // radius of the sphere struck
  RunningStats centre_height;   // y of the grain centre at contact
  std::uint64_t overlaps_at_trigger = 0;  // sections built under a grain already in contact
  std::uint64_t paths = 0;
};

struct ContactStudy {
  double grain_radius = 0.5;    // bed length unit
  double descent_angle = 0.35;  // rad below the horizontal, of every path
  double speed = 1.0;           // any: straight paths do not depend on it
  std::uint64_t paths = 20000;
  std::uint64_t seed = 1;
  unsigned threads = 0;
};

// Paths through local sections (trigger as given).
ContactStatistics section_contact_statistics(const SectionParameters& parameters,
                                             SectionTrigger trigger, const ContactStudy& study);

// The same paths over long pre-built beds, starting at random points.
ContactStatistics long_bed_contact_statistics(const BedParameters& bed,
                                              std::uint64_t bed_spheres,
                                              const ContactStudy& study);

}  // namespace saltbed
