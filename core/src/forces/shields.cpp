#include "saltbed/forces/shields.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <string>
#include <system_error>

#include "saltbed/error.hpp"
#include "saltbed/require.hpp"
#include "saltbed/support/number_text.hpp"

namespace saltbed {

namespace {

// Submerged specific gravity s - 1 = rho_s / rho - 1 after checking the inputs.
double submerged_specific_gravity(const FluidParameters& fluid, const ParticleParameters& particle,
                                  double gravity) {
  require_positive(fluid.density, "fluid density (kg/m^3)");
  require_positive(fluid.kinematic_viscosity, "kinematic viscosity (m^2/s)");
  require_positive(particle.diameter, "particle diameter (m)");
  require_positive(particle.density, "particle density (kg/m^3)");
  require_positive(gravity, "gravity (m/s^2)");
  if (!(particle.density > fluid.density)) {
    throw InputError("particle density " + shortest_text(particle.density) +
                     " kg/m^3 must exceed the fluid density " + shortest_text(fluid.density) +
                     " kg/m^3 (a grain that does not sink has no threshold of motion)");
  }
  return particle.density / fluid.density - 1.0;
}

}  // namespace

double dimensionless_grain_size(const FluidParameters& fluid, const ParticleParameters& particle,
                                double gravity) {
  const double r = submerged_specific_gravity(fluid, particle, gravity);
  const double nu = fluid.kinematic_viscosity;
  return particle.diameter * std::cbrt(r * gravity / (nu * nu));
}

double particle_reynolds_number(const FluidParameters& fluid, const ParticleParameters& particle,
                                double gravity) {
  const double r = submerged_specific_gravity(fluid, particle, gravity);
  const double d = particle.diameter;
  return std::sqrt(r * gravity * d) * d / fluid.kinematic_viscosity;
}

double critical_shields_van_rijn(double d_star) {
  require_positive(d_star, "dimensionless grain size D*");
  if (d_star <= 4.0) return 0.24 / d_star;
  if (d_star <= 10.0) return 0.14 * std::pow(d_star, -0.64);
  if (d_star <= 20.0) return 0.04 * std::pow(d_star, -0.1);
  if (d_star <= 150.0) return 0.013 * std::pow(d_star, 0.29);
  return 0.055;
}

double critical_shields_soulsby_whitehouse(double d_star) {
  require_positive(d_star, "dimensionless grain size D*");
  return 0.30 / (1.0 + 1.2 * d_star) + 0.055 * (1.0 - std::exp(-0.02 * d_star));
}

double critical_shields_brownlie(double rp) {
  require_positive(rp, "particle Reynolds number Rp");
  const double y = std::pow(rp, -0.6);
  return 0.22 * y + 0.06 * std::pow(10.0, -7.7 * y);
}

double critical_shields(const FluidParameters& fluid, const ParticleParameters& particle,
                        ShieldsCurve curve, double gravity) {
  switch (curve) {
    case ShieldsCurve::VanRijn:
      return critical_shields_van_rijn(dimensionless_grain_size(fluid, particle, gravity));
    case ShieldsCurve::SoulsbyWhitehouse:
      return critical_shields_soulsby_whitehouse(
          dimensionless_grain_size(fluid, particle, gravity));
    case ShieldsCurve::Brownlie:
      return critical_shields_brownlie(particle_reynolds_number(fluid, particle, gravity));
  }
  throw InputError("unknown Shields curve");
}

double critical_shear_velocity(const FluidParameters& fluid, const ParticleParameters& particle,
                               ShieldsCurve curve, double gravity) {
  const double theta_c = critical_shields(fluid, particle, curve, gravity);
  const double r = submerged_specific_gravity(fluid, particle, gravity);
  return std::sqrt(theta_c * r * gravity * particle.diameter);
}

double resolve_shear_velocity(const FlowParameters& flow, const FluidParameters& fluid,
                              const ParticleParameters& particle, double gravity) {
  const double given = flow.shear_velocity;
  if (!std::isfinite(given) || given < 0.0) {
    throw InputError(
        "flow shear velocity u* must be a finite number >= 0 (m/s; 0 = not given), got " +
        shortest_text(given));
  }
  if (given > 0.0) return given;
  if (!flow.transport_stage) {
    throw InputError(
        "the flow needs a shear velocity u* > 0 (m/s) or a transport stage T >= 0; neither is "
        "given");
  }
  const double stage = *flow.transport_stage;
  require_non_negative(stage, "transport stage T");
  const double u_c = critical_shear_velocity(fluid, particle, flow.shields_curve, gravity);
  // T = (u*^2 - u*c^2) / u*c^2  <=>  u* = u*c sqrt(1 + T).
  return u_c * std::sqrt(1.0 + stage);
}

}  // namespace saltbed
