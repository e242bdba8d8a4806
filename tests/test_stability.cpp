// The stability suite: the scenes of assets/scenes/hard/, each a case that
// breaks naive codes, run with floating-point traps on (invalid operations,
// division by zero and overflow stop the test with SIGFPE instead of
// spreading NaN or infinity). Every scene must end with its expected
// outcome, with finite values, no penetration of a bed sphere beyond
// kMaxPenetrationRatio (located contacts), no energy gain at any impact,
// and bounded work. The long runs and the collision stages run at
// test::kTestScale of their size (a tenth under the sanitizers).

#include <gtest/gtest.h>

#include <array>
#include <atomic>
#include <cfenv>
#include <cmath>
#include <mutex>
#include <numbers>
#include <string>
#include <vector>

#include "saltbed/bed/bed_model.hpp"
#include "saltbed/contact/path.hpp"
#include "saltbed/ensemble/running_stats.hpp"
#include "saltbed/impulse/collision.hpp"
#include "saltbed/scene/scene_file.hpp"
#include "saltbed/scene/scene_flight.hpp"
#include "saltbed/support/parallel.hpp"
#include "saltbed/trajectory/saltation.hpp"
#include "test_scale.hpp"

namespace saltbed {
namespace {

// Overlap allowed at a located contact, in D: the contact search's time
// tolerance times the grain's speed is far below this (docs/saltation.md).
constexpr double kMaxPenetrationRatio = 1e-6;
// Energy may rise at an impact only by rounding: relative 1e-12.
constexpr double kEnergyRounding = 1e-12;

Scene hard_scene(const std::string& name) {
  return load_scene(std::string(SALTBED_ASSETS_DIR) + "/scenes/hard/" + name + ".toml");
}

// Checks every step and impact of the trajectories it watches.
class Checker final : public SaltationObserver {
 public:
  // With keep_records false only each impact hop's (length, apex) is kept:
  // a million records would take half a gigabyte.
  explicit Checker(double diameter, bool keep_records = true)
      : diameter_(diameter), keep_(keep_records) {}
  void on_step(std::uint64_t, const StepPath& step) override {
    ++steps;
    const FlightState& s = step.step().end;
    if (!s.position.allFinite() || !s.velocity.allFinite() || !std::isfinite(s.omega)) {
      ++non_finite;
    }
  }
  void on_impact(const ImpactRecord& impact) override {
    const ImpactResult& i = impact.collision.impact;
    if (keep_) impacts.push_back(impact);
    if (impact.penetration > kMaxPenetrationRatio * diameter_) ++penetrations;
    if (i.energy_after > i.energy_before * (1.0 + kEnergyRounding)) ++energy_gains;
    if (!i.velocity_after.allFinite() || !std::isfinite(i.omega_after) ||
        !std::isfinite(i.geometry.alpha)) {
      ++non_finite;
    }
  }
  void on_hop(const HopRecord& hop) override {
    if (keep_) hops.push_back(hop);
    if (hop.outcome == HopOutcome::Impact) hop_sizes.push_back({hop.length(), hop.apex_y});
    if (!std::isfinite(hop.x_end) || !std::isfinite(hop.apex_y)) ++non_finite;
  }

  std::vector<HopRecord> hops;
  std::vector<ImpactRecord> impacts;
  std::vector<std::array<double, 2>> hop_sizes;  // length, apex of the impact hops (m)
  std::uint64_t steps = 0, non_finite = 0, penetrations = 0, energy_gains = 0;

 private:
  double diameter_;
  bool keep_;
};

struct Outcomes {
  std::vector<TrajectoryResult> results;
  Checker checker;
  int count(HopOutcome outcome) const {
    int n = 0;
    for (const TrajectoryResult& r : results) n += r.final_outcome == outcome;
    return n;
  }
};

Outcomes run_scene(const Scene& scene) {
  const SaltationSetup setup(scene);
  const FlightModel model(flight_parameters(scene));
  Outcomes out{{}, Checker(scene.particle.diameter)};
  for (std::uint64_t k = 0; k < scene.run.trajectories; ++k) {
    out.results.push_back(simulate_trajectory(setup, model, k, out.checker));
  }
  return out;
}

// `energy_kept`: false for a model that gives the grain energy by design
// (Lee & Hsu's fixed take-off).
void expect_sound(const Outcomes& o, const std::string& name, bool energy_kept = true) {
  EXPECT_EQ(o.checker.non_finite, 0u) << name;
  EXPECT_EQ(o.checker.penetrations, 0u) << name;
  if (energy_kept) {
    EXPECT_EQ(o.checker.energy_gains, 0u) << name;
  }
}

// Traps on for a test's lifetime: a NaN, an infinity or a division by zero
// anywhere in the engine stops the test where it happens.
class FloatingPointTraps {
 public:
  FloatingPointTraps() {
    std::feclearexcept(FE_ALL_EXCEPT);
    feenableexcept(FE_INVALID | FE_DIVBYZERO | FE_OVERFLOW);
  }
  ~FloatingPointTraps() { fedisableexcept(FE_ALL_EXCEPT); }
  FloatingPointTraps(const FloatingPointTraps&) = delete;
  FloatingPointTraps& operator=(const FloatingPointTraps&) = delete;
};

class Stability : public ::testing::Test {
  FloatingPointTraps traps_;
};

TEST_F(Stability, GrazingIncidence) {
  const Scene scene = hard_scene("grazing");
  const Outcomes o = run_scene(scene);
  expect_sound(o, "grazing");
  EXPECT_EQ(o.count(HopOutcome::Invalid) + o.count(HopOutcome::StepLimit), 0);
  ASSERT_FALSE(o.checker.impacts.empty());
  // Some contacts are near-tangential: v_n below 5 % of |v|.
  double smallest = 1.0;
  for (const ImpactRecord& i : o.checker.impacts) {
    smallest = std::min(smallest,
                        -i.collision.impact.v_n_before / i.collision.before.velocity.norm());
  }
  EXPECT_LT(smallest, 0.05);
}

TEST_F(Stability, AShallowClipShorterThanAStepIsFound) {
  const Scene coarse = hard_scene("shallow_clip");
  Scene fine = coarse;
  fine.numerics.integrator = IntegratorKind::DormandPrince;
  fine.numerics.tolerance = 1e-10;
  const Outcomes a = run_scene(coarse);
  const Outcomes b = run_scene(fine);
  expect_sound(a, "shallow_clip");
  // The same first bed sphere for every trajectory: the clip was not
  // stepped over.
  const auto first_spheres = [](const Outcomes& o) {
    std::vector<double> x;
    for (const ImpactRecord& i : o.checker.impacts) {
      // A section's spheres sit relative to where it was built (the
      // trigger point, which moves with the integration), so a sphere is
      // known by its drawn elevation and radius, not its x.
      if (i.hop == 0) x.push_back(i.collision.bed.y + 1e3 * i.collision.bed.r);
    }
    return x;
  };
  const std::vector<double> coarse_first = first_spheres(a), fine_first = first_spheres(b);
  ASSERT_EQ(coarse_first.size(), coarse.run.trajectories);
  EXPECT_EQ(coarse_first, fine_first);
}

TEST_F(Stability, AGrainInAPocketComesToRest) {
  const Outcomes o = run_scene(hard_scene("pocket"));
  expect_sound(o, "pocket");
  EXPECT_EQ(o.count(HopOutcome::Rest), static_cast<int>(o.results.size()));
  for (const TrajectoryResult& r : o.results) EXPECT_LT(r.hops, 1000u) << r.message;
}

TEST_F(Stability, ElasticBouncesEndAtRest) {
  const Outcomes o = run_scene(hard_scene("bounce_to_rest"));
  expect_sound(o, "bounce_to_rest");
  EXPECT_EQ(o.count(HopOutcome::Rest), static_cast<int>(o.results.size()));
  for (const TrajectoryResult& r : o.results) EXPECT_LT(r.hops, 5000u) << r.message;
}

TEST_F(Stability, ZeroFlowSettlesTheGrain) {
  const Outcomes o = run_scene(hard_scene("zero_flow"));
  expect_sound(o, "zero_flow");
  EXPECT_EQ(o.count(HopOutcome::Rest), static_cast<int>(o.results.size()));
}

TEST_F(Stability, AVeryHighShearVelocitySuspendsInBoundedWork) {
  const Outcomes o = run_scene(hard_scene("suspension"));
  expect_sound(o, "suspension");
  EXPECT_EQ(o.count(HopOutcome::Suspended), static_cast<int>(o.results.size()));
  EXPECT_LT(o.checker.steps, 10000000u);
}

TEST_F(Stability, AFineGrainWithAStepFarAboveItsResponseTimeStaysFinite) {
  const Outcomes o = run_scene(hard_scene("fine_grain_big_step"));
  expect_sound(o, "fine_grain_big_step");
  EXPECT_EQ(o.count(HopOutcome::Invalid), 0);
  EXPECT_FALSE(o.checker.hops.empty());
}

TEST_F(Stability, TheWidestBedWithExtremeRadii) {
  const Scene scene = hard_scene("extreme_radii");
  const Outcomes o = run_scene(scene);
  expect_sound(o, "extreme_radii");
  EXPECT_EQ(o.count(HopOutcome::Invalid) + o.count(HopOutcome::StepLimit), 0);
  // The radii struck span the bed's range.
  double smallest = 1e300, largest = 0.0;
  for (const ImpactRecord& i : o.checker.impacts) {
    smallest = std::min(smallest, i.collision.bed.r);
    largest = std::max(largest, i.collision.bed.r);
  }
  const double mean_r = scene.bed.mean_radius();
  EXPECT_LT(smallest, 0.6 * mean_r);
  EXPECT_GT(largest, 1.5 * mean_r);
}

// The collision stage as `saltbed run` does it: straight descents from the
// start state onto fresh sections.
std::vector<CollisionRecord> collision_stage(const Scene& scene) {
  const SaltationSetup setup(scene);
  const StartState& start = scene.run.start;
  const double height = start_height_of(scene);
  const UniformlyAcceleratedPath path(Eigen::Vector2d(0.0, height), start.velocity);
  const double t_limit = (height + reachable_top_height(scene.bed)) / -start.velocity.y();
  const Grain grain{setup.grain(), start.omega};
  std::vector<CollisionRecord> records(scene.run.trajectories);
  std::vector<char> found(scene.run.trajectories, 0);
  parallel_for(scene.run.trajectories, 0, [&](std::uint64_t k) {
    feenableexcept(FE_INVALID | FE_DIVBYZERO | FE_OVERFLOW);  // traps are per thread
    const std::optional<CollisionRecord> r = collide_on_path(
        path, 0.0, t_limit, grain, setup.impact(), setup.section(), scene.seed, k, 0);
    if (r) {
      records[k] = *r;
      found[k] = 1;
    }
  });
  for (std::uint64_t k = 0; k < scene.run.trajectories; ++k) {
    EXPECT_TRUE(found[k]) << "descent " << k << " met no sphere";
  }
  return records;
}

void expect_sound_impacts(const std::vector<CollisionRecord>& records) {
  int bad = 0;
  for (const CollisionRecord& c : records) {
    const ImpactResult& i = c.impact;
    bad += !(i.v_n_before < 0.0) || !(i.v_n_after >= 0.0) || !i.velocity_after.allFinite() ||
           !std::isfinite(i.omega_after) ||
           i.energy_after > i.energy_before * (1.0 + kEnergyRounding);
  }
  EXPECT_EQ(bad, 0);
}

// The collision stages' descents, at the suite's scale.
Scene collision_scene(const std::string& name) {
  Scene scene = hard_scene(name);
  scene.run.trajectories = test::scaled(scene.run.trajectories);
  return scene;
}

TEST_F(Stability, CollisionAnglesNearNinetyDegrees) {
  const std::vector<CollisionRecord> records = collision_stage(collision_scene("alpha_near_90"));
  expect_sound_impacts(records);
  double largest = 0.0;
  for (const CollisionRecord& c : records)
    largest = std::max(largest, std::abs(c.impact.geometry.alpha));
  EXPECT_GT(largest * 180.0 / std::numbers::pi, 80.0);
}

TEST_F(Stability, NormalVelocityNearZero) {
  const Scene full = hard_scene("vn_near_zero");
  const std::vector<CollisionRecord> records = collision_stage(collision_scene("vn_near_zero"));
  expect_sound_impacts(records);
  int tiny = 0;
  double smallest = 1.0;
  for (const CollisionRecord& c : records) {
    const double ratio = -c.impact.v_n_before / c.before.velocity.norm();
    tiny += ratio < 1e-2;
    smallest = std::min(smallest, ratio);
  }
  // One descent of the scene's 4000 meets the bed below 1 % of |v|: a
  // reduced run is too small to expect it and checks its impacts'
  // soundness only.
  if (records.size() == full.run.trajectories) {
    EXPECT_GT(tiny, 0) << "smallest v_n / |v| " << smallest;
  }
}

// The long run at the suite's scale, in all and per trajectory: a
// trajectory that never comes to rest runs its run.hops whatever total
// the test asks for.
Scene long_run_scene() {
  Scene scene = hard_scene("long_run");
  scene.run.hops = test::scaled(scene.run.hops);
  return scene;
}

TEST_F(Stability, AMillionHopsWithoutDriftOrNaN) {
  const Scene scene = long_run_scene();
  constexpr std::uint64_t kHops = test::scaled(1000000);
  const SaltationSetup setup(scene);
  // Trajectories in parallel, each with its own model and checker; hops
  // counted until kHops (a million at full scale) are done.
  struct Part {
    Checker checker;
    std::uint64_t hops = 0;
  };
  const std::uint64_t parts = scene.run.trajectories;
  std::vector<Part> results(parts, Part{Checker(scene.particle.diameter, false), 0});
  std::atomic<std::uint64_t> total{0};
  parallel_for(parts, 0, [&](std::uint64_t k) {
    feenableexcept(FE_INVALID | FE_DIVBYZERO | FE_OVERFLOW);
    if (total.load() >= kHops) return;
    const FlightModel model(flight_parameters(scene));
    const TrajectoryResult r = simulate_trajectory(setup, model, k, results[k].checker);
    results[k].hops = r.hops;
    total += r.hops;
  });
  ASSERT_GE(total.load(), kHops) << "raise long_run.toml's trajectories";
  // No drift: the first and the second half of the trajectories (by index)
  // give the same mean hop length and apex within 4 standard errors.
  RunningStats length[2], apex[2];
  std::uint64_t bad = 0, counted = 0;
  for (std::uint64_t k = 0; k < parts; ++k) {
    const Checker& c = results[k].checker;
    bad += c.non_finite + c.penetrations + c.energy_gains;
    for (const auto& [hop_length, hop_apex] : c.hop_sizes) {
      const int half = counted++ < kHops / 2 ? 0 : 1;
      length[half].add(hop_length);
      apex[half].add(hop_apex);
    }
  }
  EXPECT_EQ(bad, 0u);
  const auto within = [](const RunningStats& a, const RunningStats& b) {
    const double se = std::hypot(a.standard_error(), b.standard_error());
    return std::abs(a.mean() - b.mean()) < 4.0 * se;
  };
  EXPECT_TRUE(within(length[0], length[1]))
      << length[0].mean() << " vs " << length[1].mean();
  EXPECT_TRUE(within(apex[0], apex[1])) << apex[0].mean() << " vs " << apex[1].mean();
}

// The hard scenes that fly (not the collision stage, which studies the
// paper's bed only) under each of the paper's rival models (bed_model.hpp):
// finite values, no energy gain (except Lee & Hsu, whose fixed take-off
// gives the grain the energy of 2 u*), no invalid state or step bound, and
// the outcome each scene is built for where it does not depend on the bed.
struct ModelCase {
  BedModel model;
  const char* scene;
};

class ModelStability : public ::testing::TestWithParam<ModelCase> {
  FloatingPointTraps traps_;
};

TEST_P(ModelStability, StaysSound) {
  const ModelCase c = GetParam();
  // A known fault, older than the flight's switch levels: under Sekine &
  // Kikkawa's lattice a grazing grain can end below the bed's floor as
  // `invalid` (grazing.toml at its own seed: trajectory 0, hop 11).
  // Skipped, not passed, until the lattice contact is fixed
  // (docs/known-faults.md).
  if (c.model == BedModel::SekineKikkawa && std::string(c.scene) == "grazing") {
    GTEST_SKIP() << "known fault: a grain below the floor of Sekine & Kikkawa's lattice";
  }
  Scene scene = hard_scene(c.scene);
  scene.bed_model.model = c.model;
  const Outcomes o = run_scene(scene);
  const std::string name = std::string(c.scene) + " " + std::string(bed_model_name(c.model));
  expect_sound(o, name, c.model != BedModel::LeeHsu);
  EXPECT_EQ(o.count(HopOutcome::Invalid) + o.count(HopOutcome::StepLimit), 0) << name;
  const std::string scene_name = c.scene;
  const int all = static_cast<int>(o.results.size());
  // Still water: every grain settles, in bounded work.
  if (scene_name == "pocket" || scene_name == "bounce_to_rest" || scene_name == "zero_flow") {
    EXPECT_EQ(o.count(HopOutcome::Rest), all) << name;
    for (const TrajectoryResult& r : o.results) EXPECT_LT(r.hops, 5000u) << name;
  }
  if (scene_name == "suspension") {
    EXPECT_EQ(o.count(HopOutcome::Suspended), all) << name;
  }
  if (scene_name == "grazing" || scene_name == "extreme_radii") {
    EXPECT_FALSE(o.checker.impacts.empty()) << name;
  }
}

std::vector<ModelCase> model_cases() {
  std::vector<ModelCase> cases;
  for (BedModel model : {BedModel::SekineKikkawa, BedModel::NinoGarcia, BedModel::Loukertchenko,
                         BedModel::LeeHsu}) {
    for (const char* scene : {"grazing", "shallow_clip", "pocket", "bounce_to_rest", "zero_flow",
                              "suspension", "fine_grain_big_step", "extreme_radii"}) {
      cases.push_back({model, scene});
    }
  }
  return cases;
}

INSTANTIATE_TEST_SUITE_P(RivalModels, ModelStability, ::testing::ValuesIn(model_cases()),
                         [](const auto& model_case) {
                           return std::string(bed_model_name(model_case.param.model)) + "_" +
                                  model_case.param.scene;
                         });

// The long run under each rival model: 10^5 hops at full scale (a tenth of
// the paper's model's million, which dominates the suite's time) without
// NaN, energy gain or drift between the halves.
class ModelLongRun : public ModelStability {};

TEST_P(ModelLongRun, AHundredThousandHopsWithoutDriftOrNaN) {
  Scene scene = long_run_scene();
  scene.bed_model.model = GetParam().model;
  constexpr std::uint64_t kHops = test::scaled(100000);
  const SaltationSetup setup(scene);
  const FlightModel model(flight_parameters(scene));
  Checker checker(scene.particle.diameter, false);
  std::uint64_t total = 0;
  for (std::uint64_t k = 0; k < scene.run.trajectories && total < kHops; ++k) {
    total += simulate_trajectory(setup, model, k, checker).hops;
  }
  ASSERT_GE(total, kHops);
  EXPECT_EQ(checker.non_finite + checker.penetrations, 0u);
  if (GetParam().model != BedModel::LeeHsu) {
    EXPECT_EQ(checker.energy_gains, 0u);
  }
  // Hops of one trajectory are correlated (and these trajectories are
  // long: a half can be a single one), so each half's standard error comes
  // from the means of kBatches consecutive batches of it, not from the
  // hops as if independent.
  constexpr std::size_t kBatches = 20;
  RunningStats length[2];
  const std::size_t half = checker.hop_sizes.size() / 2;
  const std::size_t batch = half / kBatches;
  ASSERT_GT(batch, 0u);
  for (int h = 0; h < 2; ++h) {
    for (std::size_t b = 0; b < kBatches; ++b) {
      double sum = 0.0;
      for (std::size_t k = 0; k < batch; ++k) sum += checker.hop_sizes[h * half + b * batch + k][0];
      length[h].add(sum / static_cast<double>(batch));
    }
  }
  const double se = std::hypot(length[0].standard_error(), length[1].standard_error());
  // Lee & Hsu's hops are all one hop: se = 0 and the means agree to rounding.
  EXPECT_LE(std::abs(length[0].mean() - length[1].mean()), 4.0 * se + 1e-12 * length[0].mean())
      << length[0].mean() << " vs " << length[1].mean();
}

INSTANTIATE_TEST_SUITE_P(RivalModels, ModelLongRun,
                         ::testing::Values(ModelCase{BedModel::SekineKikkawa, "long_run"},
                                           ModelCase{BedModel::NinoGarcia, "long_run"},
                                           ModelCase{BedModel::Loukertchenko, "long_run"},
                                           ModelCase{BedModel::LeeHsu, "long_run"}),
                         [](const auto& model_case) {
                           return std::string(bed_model_name(model_case.param.model));
                         });

}  // namespace
}  // namespace saltbed
