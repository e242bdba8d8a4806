#include "explorer/history.hpp"

#include <algorithm>

namespace saltbed::explorer {

std::uint64_t History::bytes() const {
  return sample_count * sizeof(PathSample) + sphere_count * sizeof(Sphere) +
         hops.size() * sizeof(HopTrack) + impacts.size() * sizeof(ImpactTrack) +
         sections.size() * sizeof(SectionTrack);
}

std::size_t History::hop_at(std::uint64_t position) const {
  const auto after = std::upper_bound(
      hops.begin(), hops.end(), position,
      [](std::uint64_t p, const HopTrack& hop) { return p < hop.first_position; });
  return after == hops.begin() ? 0 : static_cast<std::size_t>(after - hops.begin()) - 1;
}

std::optional<std::size_t> History::impact_at_or_before(std::uint64_t position) const {
  const auto after = std::upper_bound(
      impacts.begin(), impacts.end(), position,
      [](std::uint64_t p, const ImpactTrack& impact) { return p < impact.position; });
  if (after == impacts.begin()) return std::nullopt;
  return static_cast<std::size_t>(after - impacts.begin()) - 1;
}

void History::truncate_from(std::uint64_t position) {
  while (!hops.empty() && hops.back().first_position >= position) {
    sample_count -= hops.back().path.size();
    hops.pop_back();
  }
  while (!impacts.empty() && impacts.back().position > position) impacts.pop_back();
  while (!sections.empty() && sections.back().first_position > position) {
    sphere_count -= sections.back().spheres.size();
    sections.pop_back();
  }
}

}  // namespace saltbed::explorer
