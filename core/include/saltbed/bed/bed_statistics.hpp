#pragma once
// Statistics of a generated bed: what was kept and why draws were rejected.

#include <array>
#include <cstdint>
#include <string_view>

#include "saltbed/ensemble/running_stats.hpp"

namespace saltbed {

// Why a draw (radius, elevation) was not kept, in the order the generator
// tests the rules. Paper section 2 and Fig. 5.
enum class Rejection : int {
  NonPositiveRadius = 0,  // the normal draw gave r <= 0
  Unreachable,            // |y_i - y_{i-1}| > r_i + r_{i-1}: cannot touch sphere i-1
  OverlapsEarlier,        // overlaps sphere i-2 or an older one (Fig. 5a)
  HidesPrevious,          // leaves sphere i-1 unseen from above (Fig. 5b, c)
  HidesOlder,             // leaves sphere i-2 or an older one unseen from above
  Shadowed,               // is itself unseen from above (Fig. 5d)
};
inline constexpr int kRejectionCount = 6;

// Stable snake_case name, used in JSON and CSV output.
std::string_view rejection_name(Rejection reason);

struct BedStatistics {
  std::uint64_t kept = 0;   // spheres produced
  std::uint64_t draws = 0;  // (radius, elevation) pairs drawn, kept or not
  std::array<std::uint64_t, kRejectionCount> rejected{};
  // Spheres kept, then withdrawn because no draw could follow them (dead ends).
  std::uint64_t withdrawn = 0;
  RunningStats dx;         // x_i - x_{i-1} of adjacent kept spheres (eq. 2)
  RunningStats radius;     // r of kept spheres
  RunningStats elevation;  // y of kept spheres

  std::uint64_t rejected_total() const;
  // Share of all draws rejected for `reason`.
  double rejection_rate(Rejection reason) const;
  void merge(const BedStatistics& other);
};

}  // namespace saltbed
