#include "saltbed/bed/loukertchenko.hpp"

#include <algorithm>
#include <cmath>

#include "bed_families.hpp"
#include "level_bed.hpp"

namespace saltbed {

DrawnContact loukertchenko_contact(double theta, double radius_deviate, double zeta,
                                   double grain_radius, const BedParameters& bed,
                                   double segment_length) {
  const double r_b = bed.mean_radius() + bed.radius_sd() * radius_deviate;
  const double R = grain_radius + r_b;
  // A particle centred a distance dx downstream of the grazing position
  // lies b = R - dx sin(theta) from the path: dx uniform on the segment is
  // b uniform on [R - segment sin theta, R], cut at -R (a segment longer
  // than the particle's shadow on the level of its centre).
  const double b_low = std::max(-R, R - segment_length * std::sin(theta));
  DrawnContact drawn;
  drawn.contact = straight_path_contact(theta, R - zeta * (R - b_low), R);  // zeta = 0: a graze
  drawn.bed_radius = r_b;
  return drawn;
}

namespace bed {

// Each draw takes a radius deviate and a placement; a radius r_b <= 0
// (z < -1/sigma_r) is drawn again, like the paper's beds.
CollisionRecord loukertchenko_collision(const HopContext& context, double t, const GrainState& before) {
  const Scene& scene = context.setup.scene();
  const BedParameters& bed = scene.bed;
  const double r = context.setup.grain().radius;
  const double segment = scene.bed_model.placement_segment_ratio * bed.mean_diameter;
  return drawn_level_collision(
      context, t, before, [&](double theta, RandomStream& stream) -> std::optional<DrawnContact> {
        const double z = stream.next_normal();
        const double zeta = stream.next_uniform();
        if (!(bed.mean_radius() + bed.radius_sd() * z > 0.0)) return std::nullopt;
        return loukertchenko_contact(theta, z, zeta, r, bed, segment);
      });
}

}  // namespace bed

}  // namespace saltbed
