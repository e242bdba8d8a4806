#pragma once
// Threshold of motion: the critical Shields parameter theta_c and the
// critical shear velocity u*c = sqrt(theta_c (s - 1) g D), used to turn a
// scene's transport stage T = (u*^2 - u*c^2) / u*c^2 into a shear velocity
// (docs/physics.md).
//
// Dimensionless grain size D* = D ((s - 1) g / nu^2)^(1/3) and particle
// Reynolds number Rp = sqrt((s - 1) g D) D / nu, with s = rho_s / rho; they
// are related by D*^3 = Rp^2.

#include "saltbed/forces/flow_parameters.hpp"

namespace saltbed {

// D* (dimensionless). Throws InputError unless rho > 0, nu > 0, D > 0,
// rho_s > rho and g > 0 (all finite).
double dimensionless_grain_size(const FluidParameters& fluid, const ParticleParameters& particle,
                                double gravity);
// Rp = sqrt((s - 1) g D) D / nu (dimensionless); same checks.
double particle_reynolds_number(const FluidParameters& fluid,
                                const ParticleParameters& particle, double gravity);

// van Rijn (1984, J. Hydraul. Eng. 110(10)): 0.24/D* (D* <= 4),
// 0.14 D*^-0.64 (4 < D* <= 10), 0.04 D*^-0.1 (10 < D* <= 20),
// 0.013 D*^0.29 (20 < D* <= 150), 0.055 (D* > 150). As published the pieces
// do not join exactly (relative steps of 4 %, 1 %, 5 % and 1 % at D* = 4, 10,
// 20 and 150);
// they are kept as published. D* > 0.
double critical_shields_van_rijn(double d_star);
// Soulsby & Whitehouse (1997): 0.30/(1 + 1.2 D*) + 0.055 (1 - exp(-0.02 D*)). D* > 0.
double critical_shields_soulsby_whitehouse(double d_star);
// Brownlie (1981): 0.22 Rp^-0.6 + 0.06 * 10^(-7.7 Rp^-0.6). Rp > 0.
double critical_shields_brownlie(double rp);

// theta_c of the grain for the chosen curve (dimensionless).
double critical_shields(const FluidParameters& fluid, const ParticleParameters& particle,
                        ShieldsCurve curve, double gravity);

// u*c = sqrt(theta_c (s - 1) g D) (m/s).
double critical_shear_velocity(const FluidParameters& fluid, const ParticleParameters& particle,
                               ShieldsCurve curve, double gravity);

// The flow's u* (m/s): flow.shear_velocity when it is > 0, otherwise from
// the transport stage T: u* = u*c sqrt(1 + T) with flow.shields_curve, for
// this grain in this fluid under gravity g (m/s^2). Throws InputError if
// neither is given, if shear_velocity is negative or not finite, or if T is
// negative or not finite.
double resolve_shear_velocity(const FlowParameters& flow, const FluidParameters& fluid,
                              const ParticleParameters& particle, double gravity);

}  // namespace saltbed
