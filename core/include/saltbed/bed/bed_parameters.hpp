#pragma once
// Parameters of the random bed (paper section 2).

#include <cstdint>

namespace saltbed {

// The paper's range for the spread of bed radii: sigma_r <= 0.3 r_mean.
inline constexpr double kMaxSigmaR = 0.3;

struct BedParameters {
  // Mean bed-sphere diameter d_mean (length unit of the bed; the generated
  // coordinates are in the same unit). > 0.
  double mean_diameter = 1.0;
  // Standard deviation of bed radii divided by the mean radius,
  // sigma_r / r_mean, in [0, kMaxSigmaR] (paper section 2).
  double sigma_r = 0.0;
  // Standard deviation of centroid elevations divided by d_mean,
  // sigma_y / d_mean. The paper takes d_mean = 3 sigma_y (eq. 1, after
  // Sekine & Kikkawa 1992); other values are for studies and tests. >= 0.
  double elevation_sd_ratio = 1.0 / 3.0;
  // Consecutive rejected draws after which the previous sphere counts as a
  // dead end and is withdrawn. Rarely (about once in 10^5 spheres) a sphere
  // sits almost on top of its predecessor and leaves that one seen from above
  // only through a sliver that every possible successor covers or overlaps;
  // no draw can follow it, so, like the paper's other eliminated cases, it is
  // removed and drawn again. Measured, 5 % (sigma_r = 0) to 17 % (0.3) of
  // all draws are rejected, so 1000 rejections in a row do not happen by
  // chance in an ordinary state.
  std::uint64_t dead_end_draws = 1000;
  // Bound of the whole rejection loop: draws allowed for one position of the
  // bed, withdrawn dead ends included, before the generator reports that the
  // parameters cannot produce a dense bed of spheres all seen from above.
  std::uint64_t max_draws_per_sphere = 100000;

  bool operator==(const BedParameters&) const = default;
  double mean_radius() const { return 0.5 * mean_diameter; }
  double radius_sd() const { return sigma_r * mean_radius(); }
  double elevation_sd() const { return elevation_sd_ratio * mean_diameter; }
  // Largest radius a draw can produce (exact; see kMaxNormalDeviate).
  double max_radius() const;

  // Throws InputError naming the field and its allowed range.
  void validate() const;
};

}  // namespace saltbed
