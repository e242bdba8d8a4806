// describe(impact): the rows that the Collision panel, the view's text box,
// Fig. 7 and `saltbed collide` show, with the paper's equation numbers
// (alpha eq. 4; stick impulses eq. 10, slip impulses eq. 11; the velocity
// update eq. 9) and SI units.

#include <gtest/gtest.h>

#include <stdexcept>
#include <string_view>

#include "saltbed/impulse/impact_description.hpp"

namespace saltbed {
namespace {

constexpr double kGrainRadius = 0.5e-3;  // m: a 1 mm quartz grain
constexpr double kBedRadius = 0.5e-3;    // m

// A grain straight above a bed sphere, touching it, with velocity (vx, vy).
ImpactResult impact_of(double vx, double vy, GrainState& before) {
  before.position = Eigen::Vector2d(0.0, kGrainRadius + kBedRadius);
  before.velocity = Eigen::Vector2d(vx, vy);
  before.omega = 0.0;
  return resolve_impact(before, {kGrainRadius, 2650.0}, {0.0, 0.0, kBedRadius}, ImpactParameters{});
}

TEST(ImpactDescription, StickImpactRowsNameEquationTenForTheImpulses) {
  GrainState before;
  const ImpactResult impact = impact_of(0.0, -0.3, before);  // head-on: v_tauC- = 0
  ASSERT_EQ(impact.mode, ImpactMode::Stick);
  const ImpactDescription rows = describe(impact, before);
  EXPECT_EQ(rows.at("mode").text(), "stick");
  EXPECT_EQ(rows.at("mode").equation, 10);
  EXPECT_EQ(rows.at("normal_impulse").equation, 10);
  EXPECT_EQ(rows.at("tangential_impulse").equation, 10);
  EXPECT_EQ(rows.at("normal_impulse").unit, "N s");
  EXPECT_DOUBLE_EQ(rows.at("normal_impulse").number(), impact.normal_impulse);
  EXPECT_EQ(rows.at("alpha").equation, 4);
  EXPECT_EQ(rows.at("alpha").unit, "rad");
  EXPECT_DOUBLE_EQ(rows.at("alpha").number(), impact.geometry.alpha);
  EXPECT_EQ(rows.at("velocity").equation, 9);
  EXPECT_EQ(rows.at("velocity").unit, "m/s");
  EXPECT_EQ(rows.at("velocity").moment, ImpactMoment::After);
  EXPECT_EQ(rows.at("velocity").vector(), impact.velocity_after);
  EXPECT_EQ(rows.at("velocity_before").vector(), before.velocity);
  EXPECT_EQ(rows.at("omega").unit, "rad/s");
  EXPECT_EQ(rows.at("energy_before").unit, "J");
  EXPECT_EQ(rows.at("normal").unit, "");
  EXPECT_FALSE(rows.at("normal").equation.has_value());
  EXPECT_EQ(rows.at("v_n_after").equation, 7);  // v_n+ = -e v_n-
}

TEST(ImpactDescription, SlipImpactRowsNameEquationElevenForTheImpulses) {
  GrainState before;
  const ImpactResult impact = impact_of(0.5, -0.1, before);  // |v_tauC / v_n| = 5
  ASSERT_EQ(impact.mode, ImpactMode::Slip);
  const ImpactDescription rows = describe(impact, before);
  EXPECT_EQ(rows.at("mode").text(), "slip");
  EXPECT_EQ(rows.at("mode").equation, 11);
  EXPECT_EQ(rows.at("normal_impulse").equation, 11);
  EXPECT_EQ(rows.at("tangential_impulse").equation, 11);
  EXPECT_DOUBLE_EQ(rows.at("tangential_impulse").number(), impact.tangential_impulse);
  EXPECT_EQ(rows.at("tangent").symbol, "\u03c4");
  EXPECT_EQ(impulse_equation(ImpactMode::Stick), 10);
  EXPECT_EQ(impulse_equation(ImpactMode::Slip), 11);
}

TEST(ImpactDescription, KeysAreUniqueAndUnknownKeysThrow) {
  GrainState before;
  const ImpactDescription rows = describe(impact_of(0.2, -0.2, before), before);
  for (std::size_t a = 0; a < rows.rows().size(); ++a) {
    for (std::size_t b = a + 1; b < rows.rows().size(); ++b) {
      EXPECT_NE(rows.rows()[a].key, rows.rows()[b].key);
    }
  }
  EXPECT_THROW((void)rows.at("no_such_quantity"), std::out_of_range);
}

TEST(ImpactDescription, AFixedTakeOffHasNoContactRows) {
  CollisionRecord record;
  record.impact.mode = ImpactMode::FixedTakeoff;
  record.before.velocity = Eigen::Vector2d(0.3, -0.1);
  record.impact.velocity_after = Eigen::Vector2d(0.2, 0.2);
  const ImpactDescription rows = describe(record);
  EXPECT_FALSE(rows.has("alpha"));
  EXPECT_FALSE(rows.has("mode"));
  EXPECT_FALSE(rows.has("normal_impulse"));
  EXPECT_TRUE(rows.has("velocity"));
  EXPECT_EQ(rows.at("velocity").vector(), record.impact.velocity_after);
  EXPECT_EQ(rows.at("velocity_before").vector(), record.before.velocity);
}

}  // namespace
}  // namespace saltbed
