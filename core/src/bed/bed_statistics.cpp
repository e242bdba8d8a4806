#include "saltbed/bed/bed_statistics.hpp"

#include <cassert>

namespace saltbed {

std::string_view rejection_name(Rejection reason) {
  switch (reason) {
    case Rejection::NonPositiveRadius: return "non_positive_radius";
    case Rejection::Unreachable: return "unreachable";
    case Rejection::OverlapsEarlier: return "overlaps_earlier";
    case Rejection::HidesPrevious: return "hides_previous";
    case Rejection::HidesOlder: return "hides_older";
    case Rejection::Shadowed: return "shadowed";
  }
  assert(false && "unknown rejection");
  return "unknown";
}

std::uint64_t BedStatistics::rejected_total() const {
  std::uint64_t total = 0;
  for (std::uint64_t n : rejected) total += n;
  return total;
}

double BedStatistics::rejection_rate(Rejection reason) const {
  if (draws == 0) return 0.0;
  return static_cast<double>(rejected[static_cast<int>(reason)]) / static_cast<double>(draws);
}

void BedStatistics::merge(const BedStatistics& other) {
  kept += other.kept;
  draws += other.draws;
  for (int k = 0; k < kRejectionCount; ++k) rejected[k] += other.rejected[k];
  withdrawn += other.withdrawn;
  dx.merge(other.dx);
  radius.merge(other.radius);
  elevation.merge(other.elevation);
}

}  // namespace saltbed
