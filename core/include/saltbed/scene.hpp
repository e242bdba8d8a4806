#pragma once
// A scene: everything that fixes a saltation run, written once in
// assets/scenes/*.toml and used by the command line, tests, figures, the
// viewer and the benchmarks. Fixed configuration only (as MuJoCo's mjModel):
// the changing state of a run lives elsewhere.
//
// Units are SI throughout (m, s, kg). The frame is the paper's: x
// downstream along the mean bed, y up from the mean level of bed centroids.
// Defaults are those of assets/scenes/default.toml: 0.5 mm quartz sand in
// water over a bed of the same sand.

#include <Eigen/Core>

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "saltbed/bed_model.hpp"
#include "saltbed/bed_parameters.hpp"
#include "saltbed/impulse_law.hpp"
#include "saltbed/section.hpp"

namespace saltbed {

struct FluidParameters {
  double density = 1000.0;              // rho (kg/m^3), > 0: water
  double kinematic_viscosity = 1.0e-6;  // nu (m^2/s), > 0: water at 20 C
};

struct ParticleParameters {
  double diameter = 0.5e-3;  // D (m), > 0
  double density = 2650.0;   // rho_s (kg/m^3), > rho: quartz
};

// Critical Shields parameter as a function of the dimensionless grain size
// D* = D ((s - 1) g / nu^2)^(1/3), used to turn a transport stage into u*.
enum class ShieldsCurve {
  VanRijn,             // van Rijn (1984), piecewise power laws
  SoulsbyWhitehouse,   // Soulsby & Whitehouse (1997)
  Brownlie,            // Brownlie (1981), in the particle Reynolds number
};

// Branch of the law of the wall for the mean flow velocity.
enum class WallLaw {
  Automatic,     // from k_s+ = u* k_s / nu: smooth < 5, transitional 5 to 70, rough > 70
  Smooth,        // u/u* = 2.5 ln(z u*/nu) + 5.5 (z+ > 11.6), z+ below
  Transitional,  // roughness function between the smooth and rough laws
  Rough,         // u/u* = (1/kappa) ln(30 z / k_s)
};

struct FlowParameters {
  // u* (m/s), > 0: the shear velocity. A scene gives it, or a transport
  // stage from which it is computed (resolve_shear_velocity()).
  double shear_velocity = 0.0;
  // T = (u*^2 - u*c^2) / u*c^2, >= 0, an alternative to shear_velocity.
  std::optional<double> transport_stage;
  ShieldsCurve shields_curve = ShieldsCurve::VanRijn;
  WallLaw wall_law = WallLaw::Automatic;
  // k_s (m), > 0: equivalent roughness height; the bed's mean diameter when
  // not given (0 here means "not given").
  double roughness_height = 0.0;
  // y_0 (m): elevation (paper frame) of the zero plane of the log law, the
  // origin of z = y - y_0. It sits a fraction of a diameter below the sphere
  // crests; below it (and where the law gives u < 0) the fluid is at rest.
  double zero_plane = 0.25e-3;
  double von_karman = 0.4;   // kappa, in (0, 1)
  double bed_slope = 0.0;    // channel slope angle theta (rad), in [0, pi/4)
};

// Which forces act in flight. Gravity and buoyancy (submerged weight) always
// act; an effect that is off is neither allocated nor evaluated.
struct Effects {
  bool drag = true;
  bool lift = true;
  bool added_mass = true;
  bool magnus = false;
  bool rotation = false;  // rotational drag torque on the grain's spin
  bool basset = false;    // Basset history force, with its impact part
};

enum class DragLaw {
  Yen,              // C_D = 24/Re (1 + 0.15 Re^0.5 + 0.017 Re) - 0.208/(1 + 1e4 Re^-0.5)
  SchillerNaumann,  // C_D = 24/Re (1 + 0.15 Re^0.687), 0.44 above Re = 1000
  CliftGauvin,      // Clift & Gauvin (1970)
};

struct ForceParameters {
  DragLaw drag_law = DragLaw::Yen;
  double lift_coefficient = 0.2;        // C_L (dimensionless), >= 0 (Wiberg & Smith)
  double added_mass_coefficient = 0.5;  // C_M (dimensionless), >= 0 (sphere)
  double gravity = 9.81;                // g (m/s^2), > 0
};

enum class IntegratorKind {
  ExplicitEuler,      // the paper's "iterative scheme", first order
  RungeKutta4,        // classical fourth order, fixed step
  DormandPrince,      // adaptive 5(4) with dense output (default)
  ExponentialEuler,   // drag integrated exactly over the step: stable for dt >> tau_p
};

enum class ContactDetection {
  Located,    // root of the gap on each step's dense output (default)
  EndOfStep,  // the paper's test of eq. 3 at the end of every step
};

struct NumericsParameters {
  IntegratorKind integrator = IntegratorKind::DormandPrince;
  // Fixed step (s) of ExplicitEuler, RungeKutta4 and ExponentialEuler, > 0.
  double step = 1.0e-4;
  // Dormand-Prince: relative and absolute error tolerance per step
  // (dimensionless, on the state scaled by D and u*), in (0, 0.1).
  double tolerance = 1.0e-7;
  ContactDetection contact = ContactDetection::Located;
  // Bounds (each reached bound ends the hop with a stated outcome):
  double max_hop_duration = 10.0;          // s: a longer flight is "suspended"
  std::uint64_t max_steps_per_hop = 1000000;
};

// The grain's state at the start of every trajectory.
struct StartState {
  // y of the centre (m): above the bed's reach (reachable_top_height + D/2,
  // 2.59 mm for the default bed).
  double height = 3.0e-3;
  Eigen::Vector2d velocity{0.0, 0.0};  // (m/s)
  double omega = 0.0;               // rad/s, counterclockwise-positive
};

// What a run does. A scene simulates only the stages it calls for: a bed
// study builds no flow, a collision study integrates nothing.
enum class RunStage {
  Saltation,  // flights and impacts, hop after hop (needs the flow)
  Collision,  // one impact per trajectory: a straight descent from the start
              // state onto a local section, resolved by the impulse law
  Bed,        // beds only: `trajectories` beds of `hops` spheres each
};

struct RunParameters {
  RunStage stage = RunStage::Saltation;
  std::uint64_t trajectories = 100;  // >= 1 (beds, for the bed stage)
  std::uint64_t hops = 100;          // per trajectory, >= 1 (spheres per bed, >= 2, for the bed stage)
  StartState start;
};

struct Scene {
  std::string name = "default";
  std::uint64_t seed = 1;
  FluidParameters fluid;
  FlowParameters flow;
  ParticleParameters particle;
  // mean_diameter in m, sigma_r, elevations (eq. 1): the sand of the grain.
  BedParameters bed{.mean_diameter = 0.5e-3, .sigma_r = 0.3};
  SectionStart section_start = SectionStart::Stationary;
  // The bed and collision model: the paper's, or one it reviews (bed_model.hpp).
  BedModelParameters bed_model;
  CollisionParameters collision;    // restitution, frictions, gamma of the impact
  Effects effects;
  ForceParameters forces;
  NumericsParameters numerics;
  RunParameters run;
};

}  // namespace saltbed
