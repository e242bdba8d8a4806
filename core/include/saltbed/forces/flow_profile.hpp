#pragma once
// The mean flow over the bed: a law of the wall u(y) in the height
// z = y - y_0 above the zero plane y_0 (docs/physics.md). The flow
// is steady and parallel, u_f = (u(y), 0); below the zero plane, and
// wherever a branch of the law gives u <= 0, the fluid is at rest.
//
// Branches (u* shear velocity, nu kinematic viscosity, kappa von Karman's
// constant, k_s roughness height, z+ = z u*/nu, k_s+ = u* k_s/nu):
//
//   Rough:        u/u* = (1/kappa) ln(30 z / k_s).
//   Smooth:       u+ = z+ below the join z+_j, u+ = (1/kappa) ln z+ + B
//                 above, B = kSmoothWallIntercept = 5.5 (1/kappa = 2.5 at
//                 kappa = 0.4). The join is the exact intersection of the two
//                 laws (11.635 at kappa = 0.4), not the rounded 11.6 of the
//                 literature, so that u is continuous (at 11.6 the two laws
//                 differ by 0.24 %).
//   Transitional: u+ = max(0, min(z+, (1/kappa) ln z+ + B - dB(k_s+))), the
//                 log law shifted by the roughness function dB (Hama), with
//                 the viscous sublayer kept where the log law exceeds z+.
//                 dB is the sine interpolation of Cebeci & Bradshaw (1977,
//                 "Momentum transfer in boundary layers"), a fit of
//                 Nikuradse's sand-grain data, in its generalised form (as in
//                 OpenFOAM's nutkGeneralRoughWallFunction):
//                   dB = (1/kappa) ln(C_s k_s+) sin((pi/2) ln(k_s+/k_smooth) / ln(k_rough/k_smooth))
//                 with its end points moved from Cebeci & Bradshaw's 2.25 and
//                 90 to this model's k_smooth = 5 and k_rough = 70, and
//                 C_s = exp(kappa B) / 30 (= 0.301 at kappa = 0.4), which makes
//                 dB at k_rough exactly the rough law. So the profile is
//                 continuous in k_s+ where Automatic switches branches: at
//                 k_s+ = 70 it is the rough law exactly; at k_s+ = 5 it is the
//                 smooth law exactly except below z+ = 0.11 (where the log law
//                 falls under z+ and min() takes it), a difference < 0.11 u*.
//                 Compared with the original end points (2.25, 90), dB differs
//                 by at most 0.6 (in units of u*) over 5 <= k_s+ <= 70.
//   Automatic:    Smooth for k_s+ < 5, Rough for k_s+ > 70, Transitional
//                 between.

#include <array>
#include <span>

#include "saltbed/forces/flow_parameters.hpp"

namespace saltbed {

// B of the smooth law u+ = (1/kappa) ln z+ + B (dimensionless): 5.5, the
// classical value for pipes and channels (Schlichting).
inline constexpr double kSmoothWallIntercept = 5.5;
// k_s+ below which Automatic takes the smooth law, and above which the rough
// law (dimensionless): Nikuradse's limits as quoted in scene.hpp.
inline constexpr double kSmoothRoughnessReynolds = 5.0;
inline constexpr double kRoughRoughnessReynolds = 70.0;

// The piece of the law of the wall that holds at a height: the fluid at
// rest, the viscous sublayer u = g z, or the log law u = a ln(z / z_r).
enum class FlowBranch : unsigned char { Still, Viscous, Log };

// u and du/dy at one height, sharing the work.
struct FlowSample {
  double velocity = 0.0;  // u (m/s)
  double shear = 0.0;     // du/dy (1/s)
};

// Everything the profile reads, resolved: no "not given" values remain (the
// scene's transport stage is already a u*, its k_s = 0 already the bed's
// mean diameter; flow_profile_parameters() in scene_flight.hpp does that).
struct FlowProfileParameters {
  double shear_velocity = 0.0;            // u* (m/s), > 0
  double roughness_height = 0.0;          // k_s (m), > 0: equivalent sand roughness
  double zero_plane = 0.0;                // y_0 (m), finite: origin of z = y - y_0
  double von_karman = 0.4;                // kappa (dimensionless), in (0, 1)
  double kinematic_viscosity = 1e-6;      // nu (m^2/s), > 0: sets z+ and k_s+
  WallLaw wall_law = WallLaw::Automatic;  // the branch, or Automatic by k_s+
};

class FlowProfile {
 public:
  // Throws InputError naming a value outside the ranges above.
  explicit FlowProfile(const FlowProfileParameters& parameters);
  // The same, the fields one by one (in the order of FlowProfileParameters).
  FlowProfile(double shear_velocity, double roughness_height, double zero_plane,
              double von_karman, double kinematic_viscosity, WallLaw law);

  double velocity(double y) const { return sample(y).velocity; }  // m/s
  double shear(double y) const { return sample(y).shear; }        // 1/s
  FlowSample sample(double y) const;
  // The branch sample(y) uses at y, and the sample of a given branch,
  // continued past its ends (the log law stays at rest where z <= 0). One
  // integrator step evaluates every stage on the branches of its start, so
  // that it sees an analytic right-hand side; it is cut where the path
  // reaches a kink (kinks()), and the next step takes the branches there.
  // Within a branch both give sample(y) to the bit.
  FlowBranch branch(double y) const;
  FlowSample sample(double y, FlowBranch branch) const;

  double kinematic_viscosity() const { return nu_; }    // m^2/s
  double shear_velocity() const { return u_star_; }     // m/s
  double roughness_height() const { return k_s_; }      // m
  double zero_plane() const { return y0_; }             // m
  double von_karman() const { return kappa_; }
  double roughness_reynolds() const { return u_star_ * k_s_ / nu_; }  // k_s+
  // The branch in use: Smooth, Transitional or Rough (never Automatic).
  WallLaw regime() const { return regime_; }
  // The elevations y (m, paper frame) where u(y) or u'(y) is not smooth:
  // where the fluid starts to move (the zero plane for the smooth law, the
  // log law's zero z_r above it otherwise) and where the viscous and log
  // branches meet. Between two of them u is analytic; the integrators end
  // their steps on them so that no step straddles a kink.
  std::span<const double> kinks() const { return {kinks_.data(), kink_count_}; }
  // Roughness function dB(k_s+) of the transitional branch (dimensionless).
  static double roughness_function(double ks_plus, double von_karman);

 private:
  double u_star_ = 0.0;
  double k_s_ = 0.0;
  double y0_ = 0.0;
  double kappa_ = 0.4;
  double nu_ = 1e-6;
  WallLaw regime_ = WallLaw::Rough;
  // Precomputed: the log branch is u = a ln(z / z_r), a = u*/kappa; the
  // viscous branch is u = g z, g = u*^2/nu, used for z < z_join (m).
  double a_ = 0.0;
  double inv_z_r_ = 0.0;  // 1/z_r (1/m)
  double g_ = 0.0;        // 1/s
  double z_join_ = 0.0;   // m: below it the viscous branch (0 = none)
  bool min_join_ = false;  // transitional: u = min(viscous, log) everywhere
  std::array<double, 3> kinks_{};  // y (m), ascending
  std::size_t kink_count_ = 0;
};

}  // namespace saltbed
