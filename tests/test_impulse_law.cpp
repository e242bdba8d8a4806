// The impulse law (paper section 3, eqs. 7 to 11): frame, limits,
// conservation, energy, condition 8 and its boundary, and bad input.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <iostream>
#include <limits>
#include <numbers>
#include <string>

#include "saltbed/error.hpp"
#include "saltbed/impulse/impulse_law.hpp"
#include "saltbed/random_stream.hpp"

namespace saltbed {
namespace {

// Rounding of a handful of operations on values of order 1: results that
// are exact in real arithmetic agree to this relative error.
constexpr double kRoundingTolerance = 1e-12;
// Relative error allowed for a conserved quantity (or the energy bound) over
// a random impact, where cancellation between terms of order 1 can cost a
// few more digits than a single formula does.
constexpr double kConservationTolerance = 1e-10;

constexpr double kPi = std::numbers::pi;

// A 1 mm quartz grain in water, the scale of the paper's saltation.
GrainProperties sand_grain() {
  return {0.5e-3, 2650.0};
}

ImpactParameters frictionless() {
  ImpactParameters parameters;
  parameters.kinetic_friction = 0.0;
  parameters.static_friction = 0.0;
  return parameters;
}

// A bed sphere of radius r_b touching a grain of radius r at `position`,
// with the contact normal at collision angle alpha (eq. 4): the bed sphere
// is at position + (r + r_b) (sin a, -cos a).
Sphere bed_at_angle(const Eigen::Vector2d& position, double r, double r_b, double alpha) {
  return {position.x() + (r + r_b) * std::sin(alpha), position.y() - (r + r_b) * std::cos(alpha),
          r_b};
}

GrainState state(double x, double y, double vx, double vy, double omega) {
  GrainState grain;
  grain.position = Eigen::Vector2d(x, y);
  grain.velocity = Eigen::Vector2d(vx, vy);
  grain.omega = omega;
  return grain;
}

// J omega - m' r v_tau, the angular momentum about the contact point (paper
// sign convention, which is the counterclockwise one, see impulse_law.hpp).
double contact_angular_momentum(const ImpactResult& result, double r, double v_tau, double omega) {
  return result.inertia.moment_of_inertia * omega - result.inertia.effective_mass * r * v_tau;
}

double uniform(RandomStream& stream, double lo, double hi) {
  return lo + (hi - lo) * stream.next_uniform();
}

// A random impact: angle in (-90, 90) degrees, a velocity pointing into the
// bed sphere, spin and coefficients over their ranges.
struct RandomImpact {
  GrainState grain;
  GrainProperties properties;
  Sphere bed;
  ImpactParameters parameters;
};

RandomImpact random_impact(RandomStream& stream) {
  RandomImpact impact;
  impact.properties = {uniform(stream, 1e-4, 5e-3), uniform(stream, 1100.0, 8000.0)};
  const double r = impact.properties.radius;
  const double alpha = uniform(stream, -0.49 * kPi, 0.49 * kPi);
  const double r_b = r * uniform(stream, 0.1, 3.0);
  impact.grain.position = Eigen::Vector2d(uniform(stream, -1.0, 1.0), uniform(stream, 0.0, 0.01));
  impact.bed = bed_at_angle(impact.grain.position, r, r_b, alpha);
  const Eigen::Vector2d n(-std::sin(alpha), std::cos(alpha));
  const Eigen::Vector2d tau(n.y(), -n.x());
  const double v_n = -uniform(stream, 1e-3, 2.0);
  const double v_tau = uniform(stream, -3.0, 3.0);
  impact.grain.velocity = v_n * n + v_tau * tau;
  impact.grain.omega = uniform(stream, -3.0, 3.0) / r;
  impact.parameters.restitution = stream.next_uniform();
  impact.parameters.static_friction = uniform(stream, 0.0, 1.0);
  impact.parameters.kinetic_friction = impact.parameters.static_friction * stream.next_uniform();
  impact.parameters.gamma = uniform(stream, 0.0, 2.0);
  return impact;
}

ImpactResult resolve(const RandomImpact& impact) {
  return resolve_impact(impact.grain, impact.properties, impact.bed, impact.parameters);
}

TEST(ImpulseLaw, DerivedInertiaOfASolidSphere) {
  const GrainProperties grain = sand_grain();
  const ImpactParameters parameters;
  const GrainInertia inertia = grain_inertia(grain, parameters);
  const double volume = 4.0 / 3.0 * kPi * std::pow(grain.radius, 3);
  EXPECT_NEAR(inertia.mass, 2650.0 * volume, kRoundingTolerance * inertia.mass);
  EXPECT_NEAR(inertia.moment_of_inertia, 0.4 * inertia.mass * grain.radius * grain.radius,
              kRoundingTolerance * inertia.moment_of_inertia);
  EXPECT_NEAR(inertia.added_mass, 0.5 * 1000.0 * volume, kRoundingTolerance * inertia.added_mass);
  EXPECT_NEAR(inertia.effective_mass, inertia.mass + inertia.added_mass,
              kRoundingTolerance * inertia.effective_mass);
  const double a =
      1.0 / (inertia.moment_of_inertia + inertia.effective_mass * grain.radius * grain.radius);
  EXPECT_NEAR(inertia.a, a, kRoundingTolerance * a);
}

TEST(ImpulseLaw, FlatContactFrameAndAngle) {
  // Grain straight above the bed sphere: n up, tau downstream, alpha 0.
  const ImpactResult result = resolve_impact(state(0.0, 1.0, 0.3, -1.0, 0.0), {0.5, 2650.0},
                                             {0.0, 0.0, 0.5}, ImpactParameters{});
  EXPECT_DOUBLE_EQ(result.geometry.alpha, 0.0);
  EXPECT_DOUBLE_EQ(result.geometry.normal.x(), 0.0);
  EXPECT_DOUBLE_EQ(result.geometry.normal.y(), 1.0);
  EXPECT_DOUBLE_EQ(result.geometry.tangent.x(), 1.0);
  EXPECT_DOUBLE_EQ(result.geometry.tangent.y(), 0.0);
  EXPECT_DOUBLE_EQ(result.geometry.contact_point.x(), 0.0);
  EXPECT_DOUBLE_EQ(result.geometry.contact_point.y(), 0.5);
  EXPECT_DOUBLE_EQ(result.v_n_before, -1.0);
  EXPECT_DOUBLE_EQ(result.v_tau_before, 0.3);
}

TEST(ImpulseLaw, AlphaFollowsEquation4) {
  const double r = 1e-3;
  const Eigen::Vector2d position(0.2, 0.05);
  for (double alpha : {-1.5, -0.7, -0.1, 0.0, 0.3, 0.9, 1.5}) {
    const Sphere bed = bed_at_angle(position, r, 0.8 * r, alpha);
    const Eigen::Vector2d n(-std::sin(alpha), std::cos(alpha));
    GrainState grain;
    grain.position = position;
    grain.velocity = -n + Eigen::Vector2d(0.1, 0.0);
    const ImpactResult result = resolve_impact(grain, {r, 2650.0}, bed, ImpactParameters{});
    const double eq4 = std::atan((bed.x - position.x()) / (position.y() - bed.y));
    EXPECT_NEAR(result.geometry.alpha, eq4, kRoundingTolerance) << "alpha " << alpha;
    EXPECT_NEAR(result.geometry.alpha, alpha, kRoundingTolerance) << "alpha " << alpha;
    // A bed sphere downstream of the grain gives alpha > 0 and a tangent
    // climbing downstream over it.
    if (alpha > 0.0) {
      EXPECT_GT(bed.x, position.x());
      EXPECT_GT(result.geometry.tangent.y(), 0.0);
    }
    EXPECT_GT(result.geometry.tangent.x(), 0.0);
  }
}

TEST(ImpulseLaw, ModeNames) {
  EXPECT_EQ(impact_mode_name(ImpactMode::Stick), "stick");
  EXPECT_EQ(impact_mode_name(ImpactMode::Slip), "slip");
  EXPECT_EQ(impact_mode_name(ImpactMode::FixedTakeoff), "takeoff");
}

TEST(ImpulseLaw, HeadOnImpactReversesNormalVelocityTimesE) {
  const ImpactParameters parameters;  // e = 0.65, f = 0.1
  const ImpactResult result =
      resolve_impact(state(0.0, 1.0, 0.0, -2.0, 0.0), {0.5, 2650.0}, {0.0, 0.0, 0.5}, parameters);
  EXPECT_NEAR(result.v_n_after, 0.65 * 2.0, kRoundingTolerance);
  EXPECT_NEAR(result.velocity_after.y(), 0.65 * 2.0, kRoundingTolerance);
  EXPECT_EQ(result.velocity_after.x(), 0.0);
  EXPECT_EQ(result.omega_after, 0.0);
  EXPECT_EQ(result.tangential_impulse, 0.0);
  // No contact slip to stop: that is a stick with zero tangential impulse.
  EXPECT_EQ(result.mode, ImpactMode::Stick);
  EXPECT_NEAR(result.normal_impulse, 1.65 * result.inertia.effective_mass * 2.0,
              kRoundingTolerance * result.normal_impulse);
}

TEST(ImpulseLaw, FrictionlessNormalImpactKeepsTangentialVelocityAndSpin) {
  const ImpactResult result = resolve_impact(state(0.0, 1.0, 0.5, -2.0, 3.0), {0.5, 2650.0},
                                             {0.0, 0.0, 0.5}, frictionless());
  EXPECT_NEAR(result.velocity_after.y(), 0.65 * 2.0, kRoundingTolerance);
  EXPECT_NEAR(result.velocity_after.x(), 0.5, kRoundingTolerance);
  EXPECT_EQ(result.omega_after, 3.0);
  EXPECT_EQ(result.tangential_impulse, 0.0);
  EXPECT_EQ(result.mode, ImpactMode::Slip);
}

TEST(ImpulseLaw, FrictionlessObliqueImpactKeepsTangentialVelocityAndSpin) {
  const double r = 1e-3;
  const Eigen::Vector2d position(0.0, 0.01);
  for (double alpha : {-1.2, -0.5, 0.4, 1.1}) {
    const Eigen::Vector2d n(-std::sin(alpha), std::cos(alpha));
    const Eigen::Vector2d tau(n.y(), -n.x());
    GrainState grain;
    grain.position = position;
    grain.velocity = -0.8 * n + 1.7 * tau;
    grain.omega = -40.0;
    const ImpactResult result = resolve_impact(
        grain, {r, 2650.0}, bed_at_angle(position, r, 1.3 * r, alpha), frictionless());
    EXPECT_NEAR(result.velocity_after.dot(tau), 1.7, kRoundingTolerance) << "alpha " << alpha;
    EXPECT_NEAR(result.velocity_after.dot(n), 0.65 * 0.8, kRoundingTolerance);
    EXPECT_EQ(result.omega_after, -40.0);
  }
}

TEST(ImpulseLaw, ConservesAngularMomentumAboutTheContactPoint) {
  const std::uint64_t seed = 20240601;
  std::cout << "[ seed     ] " << seed << '\n';
  RandomStream stream(seed, StreamPurpose::Experiment, 1, 0);
  int sticks = 0;
  int slips = 0;
  for (int i = 0; i < 20000; ++i) {
    const RandomImpact impact = random_impact(stream);
    const ImpactResult result = resolve(impact);
    const double r = impact.properties.radius;
    const double before =
        contact_angular_momentum(result, r, result.v_tau_before, impact.grain.omega);
    const double after = contact_angular_momentum(
        result, r, result.velocity_after.dot(result.geometry.tangent), result.omega_after);
    // Scale of the terms that cancel: J |omega| + m' r |v_tau| before and after.
    const double scale = result.inertia.moment_of_inertia *
                             (std::abs(impact.grain.omega) + std::abs(result.omega_after)) +
                         result.inertia.effective_mass * r *
                             (std::abs(result.v_tau_before) + std::abs(result.v_tau_after));
    ASSERT_NEAR(after, before, kConservationTolerance * scale)
        << "seed " << seed << " impact " << i;
    (result.mode == ImpactMode::Stick ? sticks : slips) += 1;
  }
  // Both branches were exercised.
  EXPECT_GT(sticks, 1000);
  EXPECT_GT(slips, 1000);
}

TEST(ImpulseLaw, EnergyNeverIncreases) {
  const std::uint64_t seed = 77;
  std::cout << "[ seed     ] " << seed << '\n';
  RandomStream stream(seed, StreamPurpose::Experiment, 2, 0);
  for (int i = 0; i < 20000; ++i) {
    RandomImpact impact = random_impact(stream);
    // Every fourth impact at the coefficient limits e = 0, e = 1, f = 0.
    if (i % 4 == 1) impact.parameters.restitution = 1.0;
    if (i % 4 == 2) impact.parameters.restitution = 0.0;
    if (i % 4 == 3) impact.parameters = frictionless();
    const ImpactResult result = resolve(impact);
    ASSERT_LE(result.energy_after, result.energy_before * (1.0 + kConservationTolerance))
        << "seed " << seed << " impact " << i;
    ASSERT_GE(result.energy_after, 0.0);
  }
}

TEST(ImpulseLaw, ElasticFrictionlessImpactConservesEnergy) {
  ImpactParameters parameters = frictionless();
  parameters.restitution = 1.0;
  const ImpactResult result = resolve_impact(state(0.0, 1.0, 0.7, -1.1, 2.0), {0.5, 2650.0},
                                             bed_at_angle({0.0, 1.0}, 0.5, 0.4, 0.6), parameters);
  EXPECT_NEAR(result.energy_after, result.energy_before, kRoundingTolerance * result.energy_before);
  EXPECT_NEAR(result.v_n_after, -result.v_n_before, kRoundingTolerance);
}

TEST(ImpulseLaw, PlasticImpactStopsTheNormalVelocity) {
  ImpactParameters parameters;
  parameters.restitution = 0.0;
  const ImpactResult result = resolve_impact(state(0.0, 1.0, 0.7, -1.1, 2.0), {0.5, 2650.0},
                                             bed_at_angle({0.0, 1.0}, 0.5, 0.4, -0.3), parameters);
  EXPECT_NEAR(result.v_n_after, 0.0, kRoundingTolerance);
  EXPECT_NEAR(result.velocity_after.dot(result.geometry.normal), 0.0, kRoundingTolerance);
  EXPECT_LT(result.energy_after, result.energy_before);
}

// Grain above a flat contact with v_n- = -1 and the spin chosen so that
// v_tauC- = ratio * (the boundary of condition 8).
struct BoundaryCase {
  GrainState grain;
  GrainProperties properties = sand_grain();
  Sphere bed;
  double boundary = 0.0;  // |v_tauC- / v_n-| at which condition 8 is an equality
};

BoundaryCase boundary_case(const ImpactParameters& parameters, double ratio) {
  BoundaryCase c;
  const double r = c.properties.radius;
  const GrainInertia inertia = grain_inertia(c.properties, parameters);
  c.boundary = parameters.static_friction * (1.0 + parameters.restitution) /
               (inertia.a * inertia.moment_of_inertia);
  const double v_tau = 0.2;
  const double v_tau_contact = ratio * c.boundary;  // v_n- = -1
  c.grain = state(0.0, 2.0 * r, v_tau, -1.0, (v_tau_contact - v_tau) / r);
  c.bed = {0.0, 0.0, r};
  return c;
}

TEST(ImpulseLaw, StickOrSlipOnBothSidesOfCondition8) {
  ImpactParameters parameters;
  parameters.static_friction = 0.3;
  parameters.kinetic_friction = 0.2;
  // Relative distance from the boundary, far above the rounding of v_tauC-.
  constexpr double kSide = 1e-9;
  for (double sign : {1.0, -1.0}) {
    const BoundaryCase inside = boundary_case(parameters, sign * (1.0 - kSide));
    const BoundaryCase outside = boundary_case(parameters, sign * (1.0 + kSide));
    const ImpactResult stick =
        resolve_impact(inside.grain, inside.properties, inside.bed, parameters);
    const ImpactResult slip =
        resolve_impact(outside.grain, outside.properties, outside.bed, parameters);
    // The ratio form of condition 8 as printed in the paper.
    EXPECT_LE(std::abs(stick.v_tau_contact_before / stick.v_n_before), inside.boundary);
    EXPECT_GT(std::abs(slip.v_tau_contact_before / slip.v_n_before), outside.boundary);
    EXPECT_EQ(stick.mode, ImpactMode::Stick) << "sign " << sign;
    EXPECT_EQ(slip.mode, ImpactMode::Slip) << "sign " << sign;
    // Eq. 11: friction opposes the contact slip, |I_tau| = f_k I_n.
    EXPECT_NEAR(slip.tangential_impulse, -sign * 0.2 * slip.normal_impulse,
                kRoundingTolerance * slip.normal_impulse);
  }
}

TEST(ImpulseLaw, StickStopsTheContactPoint) {
  ImpactParameters parameters;
  parameters.static_friction = 0.5;
  parameters.kinetic_friction = 0.5;
  const double r = 1e-3;
  const ImpactResult result = resolve_impact(state(0.0, 0.0, 0.1, -1.0, 50.0), {r, 2650.0},
                                             bed_at_angle({0.0, 0.0}, r, r, 0.2), parameters);
  ASSERT_EQ(result.mode, ImpactMode::Stick);
  const double v_tau_contact =
      result.velocity_after.dot(result.geometry.tangent) + r * result.omega_after;
  EXPECT_NEAR(v_tau_contact, 0.0, kRoundingTolerance);
  EXPECT_NEAR(result.v_tau_contact_after, 0.0, kRoundingTolerance);
  // Eq. 10 as printed.
  const GrainInertia& in = result.inertia;
  EXPECT_NEAR(result.tangential_impulse,
              -in.a * in.moment_of_inertia * in.effective_mass * result.v_tau_contact_before,
              kRoundingTolerance * std::abs(result.tangential_impulse));
}

TEST(ImpulseLaw, SlipDoesNotReverseTheContactSlip) {
  const double r = 1e-3;
  const ImpactResult result =
      resolve_impact(state(0.0, 0.0, 2.0, -0.5, 0.0), {r, 2650.0},
                     bed_at_angle({0.0, 0.0}, r, r, -0.2), ImpactParameters{});
  ASSERT_EQ(result.mode, ImpactMode::Slip);
  EXPECT_GT(result.v_tau_contact_before, 0.0);
  EXPECT_GT(result.v_tau_contact_after, 0.0);
  EXPECT_LT(result.v_tau_contact_after, result.v_tau_contact_before);
}

TEST(ImpulseLaw, ContinuousAcrossCondition8WhenFrictionsAreEqual) {
  ImpactParameters parameters;
  parameters.static_friction = 0.25;
  parameters.kinetic_friction = 0.25;
  for (double eps : {1e-4, 1e-6, 1e-8}) {
    for (double sign : {1.0, -1.0}) {
      const BoundaryCase inside = boundary_case(parameters, sign * (1.0 - eps));
      const BoundaryCase outside = boundary_case(parameters, sign * (1.0 + eps));
      const ImpactResult stick =
          resolve_impact(inside.grain, inside.properties, inside.bed, parameters);
      const ImpactResult slip =
          resolve_impact(outside.grain, outside.properties, outside.bed, parameters);
      ASSERT_EQ(stick.mode, ImpactMode::Stick);
      ASSERT_EQ(slip.mode, ImpactMode::Slip);
      // The inputs differ by 2 eps relative (v_tauC- of order boundary, the
      // spin by boundary * 2 eps / r); the outputs by no more than a few
      // times that. A jump between the branches would be O(1).
      const double r = inside.properties.radius;
      const double input_gap = 2.0 * eps * inside.boundary;
      EXPECT_NEAR(stick.velocity_after.x(), slip.velocity_after.x(), 4.0 * input_gap);
      EXPECT_NEAR(stick.velocity_after.y(), slip.velocity_after.y(), 4.0 * input_gap);
      EXPECT_NEAR(stick.omega_after * r, slip.omega_after * r, 4.0 * input_gap);
      EXPECT_NEAR(stick.tangential_impulse, slip.tangential_impulse,
                  4.0 * eps * std::abs(stick.tangential_impulse));
    }
  }
}

TEST(ImpulseLaw, GrazingContactIsFinite) {
  const double r = 1e-3;
  // Velocity almost along the tangent, v_n- = -1e-9 m/s: a slip with tiny
  // impulses, the grain leaving nearly as it came.
  const Eigen::Vector2d position(0.0, 0.0);
  const double alpha = 0.3;
  const Eigen::Vector2d n(-std::sin(alpha), std::cos(alpha));
  const Eigen::Vector2d tau(n.y(), -n.x());
  GrainState grain;
  grain.position = position;
  grain.velocity = 1.5 * tau - 1e-9 * n;
  const ImpactResult result =
      resolve_impact(grain, {r, 2650.0}, bed_at_angle(position, r, r, alpha), ImpactParameters{});
  EXPECT_EQ(result.mode, ImpactMode::Slip);
  EXPECT_TRUE(result.velocity_after.allFinite());
  EXPECT_TRUE(std::isfinite(result.omega_after));
  EXPECT_GT(result.velocity_after.dot(n), 0.0);
  EXPECT_NEAR(result.velocity_after.dot(tau), 1.5, 1e-8);
  EXPECT_LE(result.energy_after, result.energy_before);
}

TEST(ImpulseLaw, VanishingNormalVelocityHasAFiniteLimit) {
  const double r = 1e-3;
  const Sphere bed{0.0, 0.0, r};
  double previous_gap = 1.0;
  for (double v_n : {1e-2, 1e-5, 1e-10, 1e-20, 1e-100, 1e-300, 4.9e-324}) {
    const ImpactResult result =
        resolve_impact(state(0.0, 2.0 * r, 0.4, -v_n, 0.0), {r, 2650.0}, bed, ImpactParameters{});
    ASSERT_TRUE(result.velocity_after.allFinite()) << "v_n " << v_n;
    ASSERT_TRUE(std::isfinite(result.omega_after));
    ASSERT_TRUE(std::isfinite(result.tangential_impulse));
    // The impact fades out: the change of state shrinks with v_n.
    const double gap = std::abs(result.velocity_after.x() - 0.4) +
                       std::abs(result.velocity_after.y()) + r * std::abs(result.omega_after);
    EXPECT_LE(gap, previous_gap);
    previous_gap = gap;
  }
  EXPECT_LT(previous_gap, 1e-300);
}

TEST(ImpulseLaw, ContactNearPlusMinus90Degrees) {
  const double r = 1e-3;
  const Eigen::Vector2d position(0.0, 0.0);
  // Level with the bed centre, just above it, and just below it (alpha
  // beyond 90 degrees, outside eq. 4's arctg but valid with atan2).
  for (double alpha : {0.5 * kPi - 1e-9, 0.5 * kPi, 0.5 * kPi + 1e-3, -0.5 * kPi + 1e-9, -0.5 * kPi,
                       -0.5 * kPi - 1e-3}) {
    const Eigen::Vector2d n(-std::sin(alpha), std::cos(alpha));
    GrainState grain;
    grain.position = position;
    grain.velocity = -0.7 * n + Eigen::Vector2d(0.0, -0.3);
    const Sphere bed = bed_at_angle(position, r, r, alpha);
    const ImpactResult result = resolve_impact(grain, {r, 2650.0}, bed, ImpactParameters{});
    EXPECT_NEAR(result.geometry.alpha, alpha, 1e-9) << "alpha " << alpha;
    EXPECT_TRUE(result.velocity_after.allFinite());
    EXPECT_TRUE(std::isfinite(result.omega_after));
    EXPECT_NEAR(result.geometry.normal.norm(), 1.0, kRoundingTolerance);
    EXPECT_NEAR(result.geometry.normal.dot(result.geometry.tangent), 0.0, kRoundingTolerance);
    EXPECT_GT(result.velocity_after.dot(result.geometry.normal), 0.0);
  }
}

TEST(ImpulseLaw, VerySmallBedSphere) {
  // r_b = 1e-3 r: a bed sphere far below the paper's sigma_r = 0.3 spread,
  // the contact distance dominated by r.
  const double r = 1e-3;
  const Eigen::Vector2d position(0.01, 0.02);
  const Sphere bed = bed_at_angle(position, r, 1e-3 * r, 0.7);
  const ImpactResult result = resolve_impact(state(position.x(), position.y(), 0.5, -1.0, 10.0),
                                             {r, 2650.0}, bed, ImpactParameters{});
  EXPECT_NEAR(result.geometry.alpha, 0.7, 1e-9);
  EXPECT_TRUE(result.velocity_after.allFinite());
  EXPECT_NEAR((result.geometry.contact_point - Eigen::Vector2d(bed.x, bed.y)).norm(), bed.r,
              kContactDistanceTolerance * (r + bed.r));
  EXPECT_LE(result.energy_after, result.energy_before);
}

TEST(ImpulseLaw, ToleratesContactWithinTheNamedTolerance) {
  const double r = 1e-3;
  const double within = 0.5 * kContactDistanceTolerance;
  EXPECT_NO_THROW(resolve_impact(state(0.0, 2.0 * r * (1.0 + within), 0.0, -1.0, 0.0), {r, 2650.0},
                                 {0.0, 0.0, r}, ImpactParameters{}));
  EXPECT_NO_THROW(resolve_impact(state(0.0, 2.0 * r * (1.0 - within), 0.0, -1.0, 0.0), {r, 2650.0},
                                 {0.0, 0.0, r}, ImpactParameters{}));
}

TEST(ImpulseLaw, RejectsGrainsNotTouchingTheBedSphere) {
  const double r = 1e-3;
  const double outside = 2.0 * kContactDistanceTolerance;
  const ImpactParameters parameters;
  EXPECT_THROW(resolve_impact(state(0.0, 2.0 * r * (1.0 + outside), 0.0, -1.0, 0.0), {r, 2650.0},
                              {0.0, 0.0, r}, parameters),
               InputError);
  EXPECT_THROW(resolve_impact(state(0.0, 2.0 * r * (1.0 - outside), 0.0, -1.0, 0.0), {r, 2650.0},
                              {0.0, 0.0, r}, parameters),
               InputError);
  // Coincident centres: an error, never a NaN normal.
  EXPECT_THROW(
      resolve_impact(state(0.0, 0.0, 0.0, -1.0, 0.0), {r, 2650.0}, {0.0, 0.0, r}, parameters),
      InputError);
}

TEST(ImpulseLaw, RejectsGrainsNotApproaching) {
  const double r = 1e-3;
  const Sphere bed{0.0, 0.0, r};
  const ImpactParameters parameters;
  // At rest.
  EXPECT_THROW(resolve_impact(state(0.0, 2.0 * r, 0.0, 0.0, 5.0), {r, 2650.0}, bed, parameters),
               InputError);
  // Moving exactly tangentially, and moving away.
  EXPECT_THROW(resolve_impact(state(0.0, 2.0 * r, 1.0, 0.0, 0.0), {r, 2650.0}, bed, parameters),
               InputError);
  EXPECT_THROW(resolve_impact(state(0.0, 2.0 * r, 1.0, 0.1, 0.0), {r, 2650.0}, bed, parameters),
               InputError);
}

TEST(ImpulseLaw, RejectsNonFiniteInputs) {
  const double r = 1e-3;
  const Sphere bed{0.0, 0.0, r};
  const ImpactParameters parameters;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_THROW(resolve_impact(state(nan, 2.0 * r, 0.0, -1.0, 0.0), {r, 2650.0}, bed, parameters),
               InputError);
  EXPECT_THROW(resolve_impact(state(0.0, 2.0 * r, nan, -1.0, 0.0), {r, 2650.0}, bed, parameters),
               InputError);
  EXPECT_THROW(resolve_impact(state(0.0, 2.0 * r, 0.0, -inf, 0.0), {r, 2650.0}, bed, parameters),
               InputError);
  EXPECT_THROW(resolve_impact(state(0.0, 2.0 * r, 0.0, -1.0, nan), {r, 2650.0}, bed, parameters),
               InputError);
  EXPECT_THROW(
      resolve_impact(state(0.0, 2.0 * r, 0.0, -1.0, 0.0), {r, 2650.0}, {0.0, 0.0, nan}, parameters),
      InputError);
  EXPECT_THROW(
      resolve_impact(state(0.0, 2.0 * r, 0.0, -1.0, 0.0), {r, 2650.0}, {inf, 0.0, r}, parameters),
      InputError);
  // Finite but so large that the energy overflows.
  EXPECT_THROW(resolve_impact(state(0.0, 2.0 * r, 0.0, -1e200, 0.0), {r, 2650.0}, bed, parameters),
               InputError);
}

TEST(ImpulseLaw, RejectsInvalidParameters) {
  const double r = 1e-3;
  const GrainState grain = state(0.0, 2.0 * r, 0.0, -1.0, 0.0);
  const Sphere bed{0.0, 0.0, r};
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  auto with = [](auto change) {
    ImpactParameters parameters;
    change(parameters);
    return parameters;
  };
  const ImpactParameters bad[] = {
      with([](ImpactParameters& p) { p.restitution = -0.01; }),
      with([](ImpactParameters& p) { p.restitution = 1.01; }),
      with([&](ImpactParameters& p) { p.restitution = nan; }),
      with([](ImpactParameters& p) { p.kinetic_friction = -0.1; }),
      with([&](ImpactParameters& p) { p.kinetic_friction = nan; }),
      with([](ImpactParameters& p) { p.static_friction = -0.1; }),
      with([&](ImpactParameters& p) { p.static_friction = inf; }),
      with([](ImpactParameters& p) { p.kinetic_friction = 0.3; }),  // f_k > f_s
      with([](ImpactParameters& p) { p.fluid_density = 0.0; }),
      with([&](ImpactParameters& p) { p.fluid_density = inf; }),
      with([](ImpactParameters& p) { p.gamma = -1.0; }),
      with([&](ImpactParameters& p) { p.gamma = nan; }),
      with([](ImpactParameters& p) { p.added_mass_coefficient = -0.5; }),
      with([&](ImpactParameters& p) { p.added_mass_coefficient = inf; }),
  };
  for (const ImpactParameters& parameters : bad) {
    EXPECT_THROW(resolve_impact(grain, {r, 2650.0}, bed, parameters), InputError);
    EXPECT_THROW(parameters.validate(), InputError);
  }
  EXPECT_THROW(resolve_impact(grain, {0.0, 2650.0}, bed, ImpactParameters{}), InputError);
  EXPECT_THROW(resolve_impact(grain, {-r, 2650.0}, bed, ImpactParameters{}), InputError);
  EXPECT_THROW(resolve_impact(grain, {r, 0.0}, bed, ImpactParameters{}), InputError);
  EXPECT_THROW(resolve_impact(grain, {r, nan}, bed, ImpactParameters{}), InputError);
  EXPECT_THROW(resolve_impact(grain, {r, 2650.0}, {0.0, 0.0, 0.0}, ImpactParameters{}), InputError);
  // The limits themselves are valid.
  const ImpactParameters limits[] = {
      with([](ImpactParameters& p) { p.restitution = 0.0; }),
      with([](ImpactParameters& p) { p.restitution = 1.0; }),
      with([](ImpactParameters& p) { p.kinetic_friction = p.static_friction = 0.0; }),
      with([](ImpactParameters& p) { p.gamma = 0.0; }),
      with([](ImpactParameters& p) { p.added_mass_coefficient = 0.0; }),
  };
  for (const ImpactParameters& parameters : limits) {
    EXPECT_NO_THROW(resolve_impact(grain, {r, 2650.0}, bed, parameters));
  }
}

TEST(ImpulseLaw, ErrorMessagesNameTheProblem) {
  const double r = 1e-3;
  try {
    resolve_impact(state(0.0, 2.0 * r, 1.0, 0.5, 0.0), {r, 2650.0}, {0.0, 0.0, r},
                   ImpactParameters{});
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("not approaching"), std::string::npos) << e.what();
  }
  try {
    ImpactParameters parameters;
    parameters.restitution = 2.0;
    parameters.validate();
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("restitution"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace saltbed
