#include "saltbed/bed/lee_hsu.hpp"

#include <cmath>

#include "bed_families.hpp"
#include "saltbed/forces/flight_model.hpp"

namespace saltbed {

Eigen::Vector2d lee_hsu_takeoff(const BedModelParameters& parameters, double shear_velocity) {
  const double speed = parameters.takeoff_speed_ratio * shear_velocity;
  return {speed * std::cos(parameters.takeoff_angle), speed * std::sin(parameters.takeoff_angle)};
}

namespace bed {

// The collision is a fixed take-off: no contact geometry, no impulse law.
// The record keeps the frame of a flat bed under the grain (n up, tau
// downstream) so that the velocity components read as normal and
// tangential ones.
CollisionRecord lee_hsu_collision(const HopContext& context, double t, const GrainState& before) {
  const Scene& scene = context.setup.scene();
  const GrainProperties& grain = context.setup.grain();
  const double r = grain.radius;
  CollisionRecord collision;
  collision.trigger_time = t;
  collision.time = t;
  collision.before = before;
  const GrainInertia inertia = grain_inertia(grain, context.setup.impact());
  const Eigen::Vector2d v = lee_hsu_takeoff(scene.bed_model, context.model.shear_velocity());
  ImpactResult& result = collision.impact;
  result.geometry.normal = {0.0, 1.0};
  result.geometry.tangent = {1.0, 0.0};
  result.geometry.contact_point = before.position - Eigen::Vector2d(0.0, r);
  result.v_n_before = before.velocity.y();
  result.v_tau_before = before.velocity.x();
  result.v_tau_contact_before = before.velocity.x() + r * before.omega;
  result.velocity_after = v;
  result.omega_after = 0.0;
  result.v_n_after = v.y();
  result.v_tau_after = v.x();
  result.v_tau_contact_after = v.x();
  result.energy_before = kinetic_energy(inertia, before.velocity, before.omega);
  result.energy_after = kinetic_energy(inertia, v, 0.0);
  result.inertia = inertia;
  result.mode = ImpactMode::FixedTakeoff;
  collision.bed = {before.position.x(), before.position.y() - r, 0.0};
  return collision;
}

}  // namespace bed

}  // namespace saltbed
