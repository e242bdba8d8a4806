#include "saltbed/bed/nino_garcia.hpp"

#include <algorithm>
#include <cmath>

#include "bed_families.hpp"
#include "level_bed.hpp"

namespace saltbed {

LevelContact nino_garcia_contact(double theta, double zeta, double contact_distance,
                                 double spacing) {
  // A path passing the bed centre at signed distance b crosses the centre's
  // vertical at height h = b / cos theta. It touches the particle for
  // b <= R and clears the upstream neighbour (centre at -spacing on the
  // same level) for b >= R - spacing sin theta. h uniform on its range
  // (Nino & Garcia's random point) is b uniform on
  // [max(-R, R - spacing sin theta), R].
  const double R = contact_distance;
  const double b_low = std::max(-R, R - spacing * std::sin(theta));
  return straight_path_contact(theta, b_low + zeta * (R - b_low), R);
}

namespace bed {

// The bed particle has the mean radius; one uniform draw places the point.
CollisionRecord nino_garcia_collision(const HopContext& context, double t, const GrainState& before) {
  const Scene& scene = context.setup.scene();
  const BedParameters& bed = scene.bed;
  const double R = context.setup.grain().radius + bed.mean_radius();
  const double spacing = scene.bed_model.neighbour_spacing_ratio * bed.mean_diameter;
  return drawn_level_collision(
      context, t, before, [&](double theta, RandomStream& stream) -> std::optional<DrawnContact> {
        return DrawnContact{nino_garcia_contact(theta, stream.next_uniform(), R, spacing),
                            bed.mean_radius()};
      });
}

}  // namespace bed

}  // namespace saltbed
