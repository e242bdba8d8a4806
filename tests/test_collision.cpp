// Tests of a whole collision on a closed-form path: trigger, section,
// contact and impulse law together, and the record they leave.

#include <gtest/gtest.h>

#include <cmath>

#include "saltbed/error.hpp"
#include "saltbed/impulse/collision.hpp"

namespace saltbed {
namespace {

using Eigen::Vector2d;

SectionParameters sand_bed(SectionStart start) {
  SectionParameters parameters;
  parameters.bed.mean_diameter = 0.5e-3;  // m
  parameters.bed.sigma_r = 0.3;
  parameters.segment_length = 0.9152 * 0.5e-3;  // Table 1, sigma_r = 0.3
  parameters.start = start;
  return parameters;
}

Grain sand_grain() {
  Grain grain;
  grain.properties.radius = 0.25e-3;
  grain.properties.density = 2650.0;
  grain.omega = 30.0;
  return grain;
}

TEST(Collision, RecordsAConsistentImpactOnEveryPath) {
  const SectionParameters bed = sand_bed(SectionStart::Stationary);
  const Grain grain = sand_grain();
  const ImpactParameters impact;
  for (std::uint64_t hop = 0; hop < 500; ++hop) {
    // A parabola from 4 D above the mean level, moving downstream.
    const UniformlyAcceleratedPath path(Vector2d(0.0, 2e-3), Vector2d(0.2, -0.05),
                                        Vector2d(0.0, -6.0));
    const auto record = collide_on_path(path, 0.0, 1.0, grain, impact, bed, 7, 0, hop);
    ASSERT_TRUE(record) << "hop " << hop;
    SCOPED_TRACE("hop " + std::to_string(hop));
    EXPECT_LT(record->trigger_time, record->time);
    const double distance =
        (record->before.position - Vector2d(record->bed.x, record->bed.y)).norm();
    EXPECT_NEAR(distance, grain.properties.radius + record->bed.r, 1e-9 * distance);
    EXPECT_LT(record->impact.v_n_before, 0.0);
    EXPECT_LE(record->impact.energy_after, record->impact.energy_before * (1.0 + 1e-12));
    EXPECT_EQ(record->overlap_at_trigger, 0.0);
    ASSERT_LT(record->bed_sphere, record->section.spheres.size());
    EXPECT_EQ(record->section.spheres[record->bed_sphere].x, record->bed.x);
    EXPECT_TRUE(record->impact.velocity_after.allFinite());
    EXPECT_TRUE(std::isfinite(record->impact.omega_after));
  }
}

TEST(Collision, SameStreamSameCollision) {
  const UniformlyAcceleratedPath path(Vector2d(0.0, 2e-3), Vector2d(0.2, -0.05),
                                      Vector2d(0.0, -6.0));
  const auto a = collide_on_path(path, 0.0, 1.0, sand_grain(), {},
                                 sand_bed(SectionStart::Stationary), 11, 2, 3);
  const auto b = collide_on_path(path, 0.0, 1.0, sand_grain(), {},
                                 sand_bed(SectionStart::Stationary), 11, 2, 3);
  ASSERT_TRUE(a && b);
  EXPECT_EQ(a->time, b->time);
  EXPECT_EQ(a->impact.velocity_after, b->impact.velocity_after);
}

TEST(Collision, PaperTriggerCanStartInContactAndStaysFinite) {
  CollisionSearchOptions options;
  options.trigger = SectionTrigger::Paper;
  int overlaps = 0;
  for (std::uint64_t hop = 0; hop < 400; ++hop) {
    const UniformlyAcceleratedPath path(Vector2d(0.0, 2e-3), Vector2d(0.2, -0.1));
    const auto record = collide_on_path(path, 0.0, 1.0, sand_grain(), {},
                                        sand_bed(SectionStart::Paper), 5, 0, hop, options);
    ASSERT_TRUE(record);
    if (record->overlap_at_trigger > 0.0) {
      ++overlaps;
      EXPECT_EQ(record->time, record->trigger_time);
    }
    EXPECT_TRUE(record->impact.velocity_after.allFinite());
  }
  EXPECT_GT(overlaps, 0);
}

TEST(Collision, PathsThatNeverComeDownHaveNoCollision) {
  const UniformlyAcceleratedPath rising(Vector2d(0.0, 2e-3), Vector2d(0.2, 0.1));
  EXPECT_FALSE(collide_on_path(rising, 0.0, 1.0, sand_grain(), {},
                               sand_bed(SectionStart::Stationary), 1, 0, 0));
  const UniformlyAcceleratedPath level(Vector2d(0.0, 3e-3), Vector2d(0.2, 0.0));
  EXPECT_FALSE(collide_on_path(level, 0.0, 1.0, sand_grain(), {},
                               sand_bed(SectionStart::Stationary), 1, 0, 0));
}

TEST(Collision, PathLeavingTheSectionUpstreamIsReported) {
  // A grain moving upstream faster than the warm-up allows.
  SectionParameters bed = sand_bed(SectionStart::Stationary);
  bed.warmup_diameters = 0.5;
  const UniformlyAcceleratedPath path(Vector2d(0.0, 2e-3), Vector2d(-1.0, -0.01));
  EXPECT_THROW(collide_on_path(path, 0.0, 1.0, sand_grain(), {}, bed, 1, 0, 0), LimitError);
}

}  // namespace
}  // namespace saltbed
