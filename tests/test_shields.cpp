// Critical Shields parameter (van Rijn, Soulsby & Whitehouse, Brownlie) and
// the shear velocity of a scene given by a transport stage.

#include <gtest/gtest.h>

#include <cmath>

#include "saltbed/error.hpp"
#include "saltbed/forces/shields.hpp"
#include "saltbed/scene/scene.hpp"

namespace saltbed {
namespace {

// Rounding of a few operations.
constexpr double kTight = 1e-12;

Scene sand_scene() {
  Scene scene;
  scene.particle.diameter = 0.5e-3;
  scene.bed.mean_diameter = 0.5e-3;
  return scene;
}

// The scene's u*, its flow resolved for its grain, fluid and gravity.
double shear_velocity_of(const Scene& scene) {
  return resolve_shear_velocity(scene.flow, scene.fluid, scene.particle, scene.forces.gravity);
}

TEST(Shields, GrainSizeAndReynoldsNumber) {
  const Scene scene = sand_scene();
  const double d_star = dimensionless_grain_size(scene.fluid, scene.particle, 9.81);
  // 0.5e-3 * (1.65 * 9.81 / 1e-12)^(1/3).
  EXPECT_NEAR(d_star, 0.5e-3 * std::cbrt(1.65 * 9.81 / 1e-12), kTight * d_star);
  EXPECT_NEAR(d_star, 12.65, 0.01);
  const double rp = particle_reynolds_number(scene.fluid, scene.particle, 9.81);
  EXPECT_NEAR(d_star * d_star * d_star, rp * rp, 1e-10 * rp * rp);  // D*^3 = Rp^2
}

TEST(Shields, VanRijnPieces) {
  EXPECT_NEAR(critical_shields_van_rijn(2.0), 0.12, kTight);
  EXPECT_NEAR(critical_shields_van_rijn(8.0), 0.14 * std::pow(8.0, -0.64), kTight);
  EXPECT_NEAR(critical_shields_van_rijn(15.0), 0.04 * std::pow(15.0, -0.1), kTight);
  EXPECT_NEAR(critical_shields_van_rijn(100.0), 0.013 * std::pow(100.0, 0.29), kTight);
  EXPECT_EQ(critical_shields_van_rijn(500.0), 0.055);
  // The published pieces join within 5 %.
  for (double d : {4.0, 10.0, 20.0, 150.0}) {
    const double below = critical_shields_van_rijn(d);
    const double above = critical_shields_van_rijn(d * (1 + 1e-12));
    EXPECT_LT(std::abs(above - below) / below, 0.05) << d;
  }
}

TEST(Shields, CurvesAgreeForSand) {
  // 0.5 mm sand: all three curves give theta_c about 0.03 (within 20 %).
  const Scene scene = sand_scene();
  for (ShieldsCurve curve :
       {ShieldsCurve::VanRijn, ShieldsCurve::SoulsbyWhitehouse, ShieldsCurve::Brownlie}) {
    const double theta = critical_shields(scene.fluid, scene.particle, curve, 9.81);
    EXPECT_GT(theta, 0.025);
    EXPECT_LT(theta, 0.04);
  }
  EXPECT_NEAR(critical_shields_soulsby_whitehouse(10.0),
              0.30 / 13.0 + 0.055 * (1 - std::exp(-0.2)), kTight);
  const double y = std::pow(50.0, -0.6);
  EXPECT_NEAR(critical_shields_brownlie(50.0), 0.22 * y + 0.06 * std::pow(10.0, -7.7 * y), kTight);
}

TEST(Shields, CriticalShearVelocity) {
  const Scene scene = sand_scene();
  const double u_c = critical_shear_velocity(scene.fluid, scene.particle, ShieldsCurve::VanRijn, 9.81);
  const double theta = critical_shields_van_rijn(
      dimensionless_grain_size(scene.fluid, scene.particle, 9.81));
  EXPECT_NEAR(u_c, std::sqrt(theta * 1.65 * 9.81 * 0.5e-3), kTight);
  EXPECT_NEAR(u_c, 0.0158, 0.0003);  // about 1.6 cm/s for 0.5 mm sand
}

TEST(Shields, ResolveShearVelocity) {
  Scene scene = sand_scene();
  scene.flow.shear_velocity = 0.03;
  scene.flow.transport_stage = 5.0;
  EXPECT_EQ(shear_velocity_of(scene), 0.03);  // given u* wins
  scene.flow.shear_velocity = 0.0;
  const double u_c = critical_shear_velocity(scene.fluid, scene.particle, ShieldsCurve::VanRijn, 9.81);
  EXPECT_NEAR(shear_velocity_of(scene), u_c * std::sqrt(6.0), kTight);
  scene.flow.transport_stage = 0.0;
  EXPECT_NEAR(shear_velocity_of(scene), u_c, kTight);
}

TEST(Shields, BadInput) {
  Scene scene = sand_scene();
  scene.flow.shear_velocity = 0.0;
  scene.flow.transport_stage.reset();
  EXPECT_THROW(shear_velocity_of(scene), InputError);
  scene.flow.transport_stage = -1.0;
  EXPECT_THROW(shear_velocity_of(scene), InputError);
  scene.flow.shear_velocity = -0.1;
  EXPECT_THROW(shear_velocity_of(scene), InputError);
  scene = sand_scene();
  scene.particle.density = 900.0;
  EXPECT_THROW(dimensionless_grain_size(scene.fluid, scene.particle, 9.81), InputError);
  EXPECT_THROW(critical_shields_van_rijn(0.0), InputError);
}

}  // namespace
}  // namespace saltbed
