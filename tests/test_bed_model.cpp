// The paper's rival models (bed_model.hpp): each model's defining property,
// its geometry against closed forms, the distributions of its random
// parameters, and determinism.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <string>
#include <vector>

#include "saltbed/bed/bed_model.hpp"
#include "saltbed/bed/lattice_row.hpp"
#include "saltbed/bed/lee_hsu.hpp"
#include "saltbed/bed/loukertchenko.hpp"
#include "saltbed/bed/nino_garcia.hpp"
#include "saltbed/ensemble/running_stats.hpp"
#include "saltbed/error.hpp"
#include "saltbed/scene/scene_file.hpp"
#include "saltbed/scene/scene_flight.hpp"
#include "saltbed/section/section.hpp"
#include "saltbed/trajectory/saltation.hpp"

namespace saltbed {
namespace {

constexpr double kPi = std::numbers::pi;
// Kolmogorov-Smirnov critical value sqrt(n) D_n at the 1 % level
// (asymptotic): a uniform sample exceeds it once in a hundred seeds.
constexpr double kKolmogorov1Percent = 1.628;

Scene default_scene() { return load_scene(std::string(SALTBED_ASSETS_DIR) + "/scenes/default.toml"); }

Scene with_model(BedModel model) {
  Scene scene = default_scene();
  scene.bed_model.model = model;
  return scene;
}

// sqrt(n) times the largest distance between the empirical distribution of
// `sample` and the uniform one on [0, 1].
double kolmogorov_uniform(std::vector<double> sample) {
  std::sort(sample.begin(), sample.end());
  const double n = static_cast<double>(sample.size());
  double d = 0.0;
  for (std::size_t i = 0; i < sample.size(); ++i) {
    d = std::max({d, (static_cast<double>(i) + 1.0) / n - sample[i],
                  sample[i] - static_cast<double>(i) / n});
  }
  return std::sqrt(n) * d;
}

struct Recorder final : SaltationObserver {
  std::vector<HopRecord> hops;
  std::vector<ImpactRecord> impacts;
  void on_hop(const HopRecord& h) override { hops.push_back(h); }
  void on_impact(const ImpactRecord& i) override { impacts.push_back(i); }
};

Recorder run(const Scene& scene, std::uint64_t trajectories) {
  const SaltationSetup setup(scene);
  const FlightModel model(setup.flight());
  Recorder recorder;
  for (std::uint64_t k = 0; k < trajectories; ++k) simulate_trajectory(setup, model, k, recorder);
  return recorder;
}

// --- names and parameters --------------------------------------------------

TEST(BedModel, NamesRoundTripAndBadNamesListTheModels) {
  for (int k = 0; k < kBedModelCount; ++k) {
    const BedModel model = all_bed_models()[k];
    EXPECT_EQ(parse_bed_model(bed_model_name(model)), model);
    EXPECT_FALSE(bed_model_citation(model).empty());
  }
  EXPECT_EQ(all_bed_models()[0], BedModel::Kharlamov);
  try {
    parse_bed_model("sekine");
    FAIL() << "accepted an unknown model";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("\"sekine_kikkawa\""), std::string::npos) << what;
    EXPECT_NE(what.find("\"lee_hsu\""), std::string::npos) << what;
  }
}

TEST(BedModel, SceneKeysParseValidateAndRoundTrip) {
  Scene scene = default_scene();
  set_scene_value(scene, "bed.model", "\"loukertchenko\"");
  set_scene_value(scene, "bed.impact_level", "1.0e-4");
  set_scene_value(scene, "bed.placement_segment_ratio", "0.8");
  set_scene_value(scene, "collision.takeoff_angle", "0.5");
  EXPECT_EQ(scene.bed_model.model, BedModel::Loukertchenko);
  const Scene again = parse_scene(scene_to_toml(scene), "round trip");
  EXPECT_EQ(again.bed_model, scene.bed_model);
  EXPECT_EQ(*again.bed_model.impact_level, 1.0e-4);
  EXPECT_EQ(parse_scene(scene_to_toml(default_scene()), "default").bed_model,
            BedModelParameters{});

  Scene bad = default_scene();
  EXPECT_THROW(set_scene_value(bad, "bed.model", "\"bogus\""), InputError);
  EXPECT_THROW(set_scene_value(bad, "collision.takeoff_angle", "1.6"), InputError);
  EXPECT_THROW(set_scene_value(bad, "bed.neighbour_spacing_ratio", "0.0"), InputError);
  EXPECT_THROW(set_scene_value(bad, "collision.takeoff_speed_ratio", "-2.0"), InputError);
  // The bed and collision stages study the paper's bed only.
  Scene stage = default_scene();
  set_scene_value(stage, "bed.model", "\"nino_garcia\"");
  try {
    set_scene_value(stage, "run.stage", "\"collision\"");
    FAIL() << "accepted a rival model in the collision stage";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bed.model"), std::string::npos) << e.what();
  }
}

// --- geometry ----------------------------------------------------------------

TEST(BedModel, AStraightPathFirstTouchesAtTheContactDistance) {
  const double R = 1.0;
  for (double theta : {0.05, 0.3, 0.8, 1.2, kPi / 2}) {
    const Eigen::Vector2d u(std::cos(theta), -std::sin(theta));
    for (double b : {-0.999, -0.5, 0.0, 0.4, 0.9, 1.0}) {
      const LevelContact c = straight_path_contact(theta, b, R);
      EXPECT_NEAR(c.offset.norm(), R, 1e-14) << theta << " " << b;
      // Approaching (or grazing) at the touch: the first root, not the second.
      EXPECT_LE(c.offset.dot(u), 1e-14) << theta << " " << b;
      // The path passes the centre at distance |b| (on the upper side for b > 0).
      const Eigen::Vector2d p(std::sin(theta), std::cos(theta));
      EXPECT_NEAR(c.offset.dot(p), b, 1e-14);
      EXPECT_DOUBLE_EQ(c.alpha, std::atan2(-c.offset.x(), c.offset.y()));
    }
  }
}

TEST(BedModel, NinoGarciaRangeRunsFromClearingTheNeighbourToAGraze) {
  const double R = 1.0, spacing = 1.0;
  for (double theta : {0.1, 0.35, 0.7, 1.0}) {
    const Eigen::Vector2d u(std::cos(theta), -std::sin(theta));
    // zeta = 1: a graze, normal perpendicular to the path, alpha = -theta.
    const LevelContact graze = nino_garcia_contact(theta, 1.0, R, spacing);
    EXPECT_NEAR(graze.offset.dot(u), 0.0, 1e-14);
    EXPECT_NEAR(graze.alpha, -theta, 1e-14);
    // zeta = 0: the path just clears the upstream neighbour at (-spacing, 0).
    const LevelContact low = nino_garcia_contact(theta, 0.0, R, spacing);
    const Eigen::Vector2d neighbour(-spacing, 0.0);
    const Eigen::Vector2d rel = low.offset - neighbour;
    const double distance = std::abs(rel.x() * u.y() - rel.y() * u.x());
    EXPECT_NEAR(distance, R, 1e-14) << theta;
    // The crossing of the bed particle's vertical is affine in zeta: the
    // random point is uniform on the vertical (Nino & Garcia 1994), from
    // its top end at R / cos(theta).
    const auto crossing = [theta](const LevelContact& c) {
      return c.offset.y() + c.offset.x() * std::tan(theta);
    };
    const LevelContact mid = nino_garcia_contact(theta, 0.5, R, spacing);
    EXPECT_NEAR(crossing(mid), 0.5 * (crossing(low) + crossing(graze)), 1e-13);
    EXPECT_NEAR(crossing(graze), R / std::cos(theta), 1e-13);
  }
}

TEST(BedModel, LoukertchenkoPlacesTheParticleOnItsSegmentFromTheGraze) {
  BedParameters bed{.mean_diameter = 1.0, .sigma_r = 0.3};
  const double r = 0.5, segment = 1.0;
  for (double theta : {0.2, 0.6, 1.1}) {
    for (double z : {-1.5, 0.0, 2.0}) {
      const DrawnContact graze = loukertchenko_contact(theta, z, 0.0, r, bed, segment);
      const DrawnContact far = loukertchenko_contact(theta, z, 1.0, r, bed, segment);
      const double r_b = bed.mean_radius() + bed.radius_sd() * z;
      EXPECT_DOUBLE_EQ(graze.bed_radius, r_b);
      const double R = r + r_b;
      EXPECT_NEAR(graze.contact.offset.norm(), R, 1e-14);
      const Eigen::Vector2d u(std::cos(theta), -std::sin(theta));
      EXPECT_NEAR(graze.contact.offset.dot(u), 0.0, 1e-14);
      // A particle dx downstream lies dx sin(theta) further below the path.
      const Eigen::Vector2d p(std::sin(theta), std::cos(theta));
      const double dx = (graze.contact.offset.dot(p) - far.contact.offset.dot(p)) / std::sin(theta);
      EXPECT_NEAR(dx, std::min(segment, 2.0 * R / std::sin(theta)), 1e-13);
    }
  }
}

TEST(BedModel, LeeHsuTakesOffAtTwiceTheShearVelocityAt45Degrees) {
  const Eigen::Vector2d v = lee_hsu_takeoff(BedModelParameters{}, 0.03);
  EXPECT_NEAR(v.norm(), 0.06, 1e-16);
  EXPECT_NEAR(std::atan2(v.y(), v.x()), kPi / 4, 1e-15);
}

// --- Sekine & Kikkawa: the lattice -------------------------------------------

SectionParameters lattice_parameters() {
  SectionParameters p;
  p.bed = BedParameters{.mean_diameter = 0.5e-3, .sigma_r = 0.3};
  p.model = BedModel::SekineKikkawa;
  p.segment_length = 0.457e-3;
  return p;
}

TEST(BedModel, SekineKikkawaSpheresAreEqualAndExactlyOneDiameterApart) {
  const SectionParameters p = lattice_parameters();
  const double d = p.bed.mean_diameter;
  Section section(p, 0.0, 3, 4, 0);
  section.extend_to(2000 * d, 0.25e-3);
  const std::vector<Sphere>& s = section.spheres();
  ASSERT_GT(s.size(), 2000u);
  RunningStats elevation;
  for (std::size_t i = 0; i < s.size(); ++i) {
    EXPECT_EQ(s[i].r, 0.5 * d);
    elevation.add(s[i].y);
    if (i > 0) {
      // x_i = x_0 + i d_b: spacing d_b to the rounding of x.
      EXPECT_NEAR(s[i].x - s[i - 1].x, d, 4e-16 * std::abs(s[i].x) + 1e-20) << i;
    }
  }
  // Elevations Gaussian with sigma_y = d / 3 (eq. 1): mean and sd within 4
  // standard errors (the sd's is sigma / sqrt(2 n)).
  const double sigma_y = p.bed.elevation_sd();
  const double n = static_cast<double>(elevation.count());
  EXPECT_NEAR(elevation.mean(), 0.0, 4.0 * sigma_y / std::sqrt(n));
  EXPECT_NEAR(elevation.stddev(), sigma_y, 4.0 * sigma_y / std::sqrt(2.0 * n));
}

TEST(BedModel, SekineKikkawaIsOneBedAlongTheWholePathOfATrajectory) {
  const SectionParameters p = lattice_parameters();
  const double d = p.bed.mean_diameter;
  // Two sections of trajectory 4 (the 1st and the 8th descent), built at
  // different places: where they overlap they hold the same spheres.
  Section first(p, 0.0, 3, 4, 0);
  first.extend_to(60 * d, 0.25e-3);
  Section later(p, 25.3 * d, 3, 4, 7);
  later.extend_to(60 * d, 0.25e-3);
  int shared = 0;
  for (const Sphere& a : later.spheres()) {
    for (const Sphere& b : first.spheres()) {
      if (std::abs(a.x - b.x) < 1e-3 * d) {
        EXPECT_EQ(a.y, b.y);
        EXPECT_EQ(a.x, b.x);
        ++shared;
      }
    }
  }
  EXPECT_GT(shared, 40);
  // Another trajectory has another bed.
  Section other(p, 0.0, 3, 5, 0);
  other.extend_to(60 * d, 0.25e-3);
  EXPECT_NE(other.spheres()[5].y, first.spheres()[5].y);
}

TEST(BedModel, SekineKikkawaRunStrikesOnlyLatticeSpheres) {
  Scene scene = with_model(BedModel::SekineKikkawa);
  scene.run.hops = 50;
  const Recorder r = run(scene, 10);
  ASSERT_GT(r.impacts.size(), 300u);
  const double d = scene.bed.mean_diameter;
  std::vector<double> origin(10, std::nan(""));
  for (const ImpactRecord& i : r.impacts) {
    EXPECT_EQ(i.collision.bed.r, 0.5 * d);
    double& x0 = origin[i.trajectory];
    if (std::isnan(x0)) x0 = i.collision.bed.x;
    const double cells = (i.collision.bed.x - x0) / d;
    EXPECT_NEAR(cells, std::round(cells), 1e-9) << i.trajectory << " " << i.hop;
  }
}

TEST(BedModel, SekineKikkawaLatticeOriginCanBeFixed) {
  Scene scene = with_model(BedModel::SekineKikkawa);
  scene.run.hops = 20;
  const double d = scene.bed.mean_diameter;
  set_scene_value(scene, "bed.lattice_origin", "0.1e-3");
  const Recorder r = run(scene, 6);
  ASSERT_GT(r.impacts.size(), 60u);
  for (const ImpactRecord& i : r.impacts) {
    // Every trajectory's lattice has its spheres at 0.1 mm + i d_b.
    const double cells = (i.collision.bed.x - 0.1e-3) / d;
    EXPECT_NEAR(cells, std::round(cells), 1e-9) << i.trajectory << " " << i.hop;
  }
  EXPECT_THROW(set_scene_value(scene, "bed.lattice_origin", "0.5e-3"), InputError);
  EXPECT_THROW(set_scene_value(scene, "bed.lattice_origin", "-1e-5"), InputError);
}

// --- the level models ----------------------------------------------------------

// zeta recovered from a level collision: b = offset . p on [b_low, R].
double recovered_zeta(const ImpactRecord& i, double R, double segment) {
  const Eigen::Vector2d v = i.collision.before.velocity;
  const double theta = std::atan2(-v.y(), std::abs(v.x()));
  Eigen::Vector2d offset = i.collision.before.position -
                           Eigen::Vector2d(i.collision.bed.x, i.collision.bed.y);
  if (v.x() < 0.0) offset.x() = -offset.x();
  const double b = offset.dot(Eigen::Vector2d(std::sin(theta), std::cos(theta)));
  const double b_low = std::max(-R, R - segment * std::sin(theta));
  return (b - b_low) / (R - b_low);
}

TEST(BedModel, NinoGarciaRandomPointIsUniformAndTheAngleFollowsItsGeometry) {
  Scene scene = with_model(BedModel::NinoGarcia);
  scene.run.hops = 100;
  const Recorder rec = run(scene, 40);
  ASSERT_GT(rec.impacts.size(), 3000u);
  const double r = 0.5 * scene.particle.diameter;
  const double r_b = scene.bed.mean_radius();
  const double R = r + r_b;
  const double level = impact_level(scene.bed_model, scene.bed);
  std::vector<double> zeta;
  for (const ImpactRecord& i : rec.impacts) {
    const CollisionRecord& c = i.collision;
    // The impact happens where the grain's lowest point reaches the level.
    EXPECT_NEAR(c.before.position.y() - r, level, 1e-9 * scene.particle.diameter);
    EXPECT_EQ(c.bed.r, r_b);
    const Eigen::Vector2d offset = c.before.position - Eigen::Vector2d(c.bed.x, c.bed.y);
    EXPECT_NEAR(offset.norm(), R, 1e-12 * R);
    // The impulse law's angle is the geometry's (eq. 4 on the implied particle).
    EXPECT_NEAR(c.impact.geometry.alpha, std::atan2(-offset.x(), offset.y()), 1e-12);
    zeta.push_back(recovered_zeta(i, R, scene.bed_model.neighbour_spacing_ratio *
                                            scene.bed.mean_diameter));
  }
  for (double z : zeta) {
    EXPECT_GE(z, -1e-9);
    EXPECT_LE(z, 1.0 + 1e-9);
  }
  EXPECT_LT(kolmogorov_uniform(zeta), kKolmogorov1Percent);
}

TEST(BedModel, LoukertchenkoRadiiAreGaussianAndPlacementsUniform) {
  Scene scene = with_model(BedModel::Loukertchenko);
  scene.run.hops = 100;
  const Recorder rec = run(scene, 40);
  ASSERT_GT(rec.impacts.size(), 3000u);
  const double r = 0.5 * scene.particle.diameter;
  RunningStats radius;
  std::vector<double> zeta;
  for (const ImpactRecord& i : rec.impacts) {
    const double r_b = i.collision.bed.r;
    EXPECT_GT(r_b, 0.0);
    radius.add(r_b);
    zeta.push_back(recovered_zeta(
        i, r + r_b, scene.bed_model.placement_segment_ratio * scene.bed.mean_diameter));
  }
  const double n = static_cast<double>(radius.count());
  const double sd = scene.bed.radius_sd();
  EXPECT_NEAR(radius.mean(), scene.bed.mean_radius(), 4.0 * sd / std::sqrt(n));
  EXPECT_NEAR(radius.stddev(), sd, 4.0 * sd / std::sqrt(2.0 * n));
  EXPECT_LT(kolmogorov_uniform(zeta), kKolmogorov1Percent);
}

TEST(BedModel, LeeHsuEveryTakeOffIsTwiceTheShearVelocityAt45Degrees) {
  Scene scene = with_model(BedModel::LeeHsu);
  scene.run.hops = 30;
  const Recorder rec = run(scene, 5);
  const FlightModel model(flight_parameters(scene));
  const Eigen::Vector2d takeoff = lee_hsu_takeoff(scene.bed_model, model.shear_velocity());
  ASSERT_EQ(rec.impacts.size(), 5u * 31u);
  for (const ImpactRecord& i : rec.impacts) {
    EXPECT_FALSE(i.collision.has_geometry());
    EXPECT_EQ(i.collision.impact.mode, ImpactMode::FixedTakeoff);
    EXPECT_EQ(i.collision.impact.velocity_after, takeoff);
    EXPECT_EQ(i.collision.impact.omega_after, 0.0);
  }
  EXPECT_NEAR(takeoff.norm(), 2.0 * model.shear_velocity(), 1e-15);
  EXPECT_NEAR(std::atan2(takeoff.y(), takeoff.x()), kPi / 4, 1e-15);
  // Every saltation hop starts from the same state over a uniform flow:
  // they are one hop, repeated.
  std::vector<double> lengths;
  for (const HopRecord& h : rec.hops) {
    if (h.hop > 0) lengths.push_back(h.length());
  }
  const auto [lo, hi] = std::minmax_element(lengths.begin(), lengths.end());
  EXPECT_LT(*hi - *lo, 1e-9 * scene.particle.diameter);
}

// --- determinism ---------------------------------------------------------------

class EveryModel : public ::testing::TestWithParam<BedModel> {};

TEST_P(EveryModel, ASeedGivesTheSameTrajectoriesInAnyOrder) {
  Scene scene = with_model(GetParam());
  scene.run.hops = 20;
  const Recorder forward = run(scene, 6);
  // Trajectory 4 alone, from a fresh setup: the same bits as in the run.
  const SaltationSetup setup(scene);
  const FlightModel model(setup.flight());
  Recorder alone;
  simulate_trajectory(setup, model, 4, alone);
  std::vector<HopRecord> expected;
  for (const HopRecord& h : forward.hops) {
    if (h.trajectory == 4) expected.push_back(h);
  }
  ASSERT_EQ(alone.hops.size(), expected.size());
  for (std::size_t k = 0; k < expected.size(); ++k) {
    EXPECT_EQ(alone.hops[k].x_end, expected[k].x_end);
    EXPECT_EQ(alone.hops[k].apex_y, expected[k].apex_y);
    EXPECT_EQ(alone.hops[k].duration, expected[k].duration);
  }
  // Another seed, another run (Lee & Hsu draws nothing: the same).
  Scene reseeded = scene;
  reseeded.seed = scene.seed + 1;
  const Recorder other = run(reseeded, 6);
  const bool same = other.hops.size() == forward.hops.size() &&
                    std::equal(other.hops.begin(), other.hops.end(), forward.hops.begin(),
                               [](const HopRecord& a, const HopRecord& b) {
                                 return a.x_end == b.x_end;
                               });
  EXPECT_EQ(same, GetParam() == BedModel::LeeHsu);
}

INSTANTIATE_TEST_SUITE_P(Models, EveryModel,
                         ::testing::Values(BedModel::Kharlamov, BedModel::SekineKikkawa,
                                           BedModel::NinoGarcia, BedModel::Loukertchenko,
                                           BedModel::LeeHsu),
                         [](const auto& model) { return std::string(bed_model_name(model.param)); });

}  // namespace
}  // namespace saltbed
