// Tests of the random bed (paper section 2): the rules of eq. 2 and Fig. 5
// hold for every sphere, the draws have the stated distributions, a seed
// gives the same bed, and every rejection loop ends.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include "saltbed/bed/bed_generator.hpp"
#include "saltbed/bed/outline.hpp"
#include "saltbed/error.hpp"

namespace saltbed {
namespace {

// Neighbours touch by eq. 2: the centre distance equals r_i + r_{i-1} to
// this relative tolerance (eq. 2 is one square root), plus the rounding of
// the x coordinates themselves, which grow along the bed: a few ulps of x.
constexpr double kContactTolerance = 1e-12;
constexpr double kCoordinateUlps = 4.0;
// Spheres that are not neighbours must not overlap; a distance short of
// r_i + r_j by less than this (relative) is rounding, not overlap.
constexpr double kOverlapTolerance = 1e-12;

std::vector<Sphere> make_bed(double sigma_r, std::size_t count, std::uint64_t seed,
                             BedStatistics* statistics = nullptr) {
  BedParameters parameters;
  parameters.sigma_r = sigma_r;
  BedGenerator generator(parameters, RandomStream(seed, StreamPurpose::BedDraws, 0, 0));
  std::vector<Sphere> bed;
  bed.reserve(count);
  for (std::size_t i = 0; i < count; ++i) bed.push_back(generator.next());
  if (statistics) *statistics = generator.statistics();
  return bed;
}

class BedRules : public ::testing::TestWithParam<double> {};

TEST_P(BedRules, NeighboursTouchExactly) {
  const std::vector<Sphere> bed = make_bed(GetParam(), 20000, 101);
  for (std::size_t i = 1; i < bed.size(); ++i) {
    const double distance = std::hypot(bed[i].x - bed[i - 1].x, bed[i].y - bed[i - 1].y);
    const double sum = bed[i].r + bed[i - 1].r;
    const double tolerance = kContactTolerance * sum +
                             kCoordinateUlps * std::numeric_limits<double>::epsilon() * bed[i].x;
    ASSERT_NEAR(distance, sum, tolerance) << "sphere " << i;
    ASSERT_GE(bed[i].x, bed[i - 1].x) << "eq. 2 places each sphere downstream, sphere " << i;
  }
}

TEST_P(BedRules, NoSphereOverlapsAnother) {
  const std::vector<Sphere> bed = make_bed(GetParam(), 20000, 102);
  const double largest = std::max_element(bed.begin(), bed.end(), [](auto& a, auto& b) {
                           return a.r < b.r;
                         })->r;
  for (std::size_t i = 0; i < bed.size(); ++i) {
    for (std::size_t j = i + 2; j < bed.size() && bed[j].x - bed[i].x < 2.0 * largest; ++j) {
      const double distance = std::hypot(bed[j].x - bed[i].x, bed[j].y - bed[i].y);
      ASSERT_GE(distance, (bed[i].r + bed[j].r) * (1.0 - kOverlapTolerance))
          << "spheres " << i << " and " << j;
    }
  }
}

TEST_P(BedRules, EverySphereIsSeenFromAbove) {
  const std::vector<Sphere> bed = make_bed(GetParam(), 20000, 103);
  // The check over the finished bed is independent of the generator's
  // incremental bookkeeping: every sphere against all spheres near it.
  constexpr std::size_t kReach = 8;
  for (std::size_t i = 0; i < bed.size(); ++i) {
    const std::size_t lo = i > kReach ? i - kReach : 0;
    const std::size_t hi = std::min(bed.size(), i + kReach + 1);
    const std::vector<Sphere> near(bed.begin() + static_cast<std::ptrdiff_t>(lo),
                                   bed.begin() + static_cast<std::ptrdiff_t>(hi));
    ASSERT_TRUE(is_visible(visible_part(near, i - lo), bed[i])) << "sphere " << i;
  }
}

TEST_P(BedRules, StatisticsAccountForEveryDraw) {
  BedStatistics stats;
  const std::vector<Sphere> bed = make_bed(GetParam(), 20000, 104, &stats);
  EXPECT_EQ(stats.kept, bed.size());
  // Every draw is rejected, or kept (returned, withdrawn, or still placed
  // ahead of the last returned sphere).
  EXPECT_EQ(stats.draws, stats.rejected_total() + stats.kept + stats.withdrawn + kBedLookahead);
  EXPECT_EQ(stats.dx.count(), bed.size() - 1);
  EXPECT_NEAR(stats.dx.mean(), (bed.back().x - bed.front().x) / static_cast<double>(bed.size() - 1), 1e-12);
}

INSTANTIATE_TEST_SUITE_P(PaperSigmas, BedRules, ::testing::Values(0.0, 0.1, 0.2, 0.25, 0.3));

TEST(BedGenerator, EveryRuleOfThePaperRejectsSomeDrawsAtSigma03) {
  BedStatistics stats;
  make_bed(0.3, 200000, 7, &stats);
  for (int k = 0; k < kRejectionCount; ++k) {
    EXPECT_GT(stats.rejected[k], 0u) << rejection_name(static_cast<Rejection>(k));
  }
}

TEST(BedGenerator, RadiiFollowTheirNormalWhenNoRuleRejects) {
  // With all centroids at the mean level nothing can overlap, hide or be
  // hidden, so the kept radii are the raw draws: Normal(r_mean, sigma_r r_mean).
  BedParameters parameters;
  parameters.sigma_r = 0.2;
  parameters.mean_diameter = 2.0;
  parameters.elevation_sd_ratio = 0.0;
  BedGenerator generator(parameters, RandomStream(9, StreamPurpose::BedDraws));
  constexpr int kCount = 100000;
  for (int i = 0; i < kCount; ++i) generator.next();
  const BedStatistics& stats = generator.statistics();
  EXPECT_EQ(stats.rejected_total(), 0u);
  const double sd = 0.2 * 1.0;
  // 5 standard errors of the mean and of the sd (sd / sqrt(2N)).
  EXPECT_NEAR(stats.radius.mean(), 1.0, 5.0 * sd / std::sqrt(kCount));
  EXPECT_NEAR(stats.radius.stddev(), sd, 5.0 * sd / std::sqrt(2.0 * kCount));
}

TEST(BedGenerator, ElevationsFollowTheirNormalWhenNoRuleRejects) {
  // Equal spheres with a small elevation spread: every draw fits.
  BedParameters parameters;
  parameters.sigma_r = 0.0;
  parameters.elevation_sd_ratio = 0.05;
  BedGenerator generator(parameters, RandomStream(10, StreamPurpose::BedDraws));
  constexpr int kCount = 100000;
  for (int i = 0; i < kCount; ++i) generator.next();
  const BedStatistics& stats = generator.statistics();
  EXPECT_EQ(stats.rejected_total(), 0u);
  EXPECT_NEAR(stats.elevation.mean(), 0.0, 5.0 * 0.05 / std::sqrt(kCount));
  EXPECT_NEAR(stats.elevation.stddev(), 0.05, 5.0 * 0.05 / std::sqrt(2.0 * kCount));
}

TEST(BedGenerator, PaperBedKeepsTheDrawnSpreads) {
  // With the paper's parameters the rules reject some draws, which biases the
  // kept spheres slightly: measured +1.2 % in mean radius and -5 % in
  // elevation sd at sigma_r = 0.3. Tolerances: 3 % and 8 %.
  BedStatistics stats;
  make_bed(0.3, 100000, 12, &stats);
  EXPECT_NEAR(stats.radius.mean(), 0.5, 0.03 * 0.5);
  EXPECT_NEAR(stats.radius.stddev(), 0.15, 0.08 * 0.15);
  EXPECT_NEAR(stats.elevation.mean(), 0.0, 0.01);
  EXPECT_NEAR(stats.elevation.stddev(), 1.0 / 3.0, 0.08 / 3.0);
}

TEST(BedGenerator, SameSeedSameBytes) {
  const std::vector<Sphere> a = make_bed(0.3, 5000, 77);
  const std::vector<Sphere> b = make_bed(0.3, 5000, 77);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(Sphere)), 0);
  const std::vector<Sphere> c = make_bed(0.3, 5000, 78);
  EXPECT_NE(std::memcmp(a.data(), c.data(), a.size() * sizeof(Sphere)), 0);
}

std::uint64_t fnv1a(const void* data, std::size_t size) {
  const auto* bytes = static_cast<const unsigned char*>(data);
  std::uint64_t hash = 0xcbf29ce484222325ULL;
  for (std::size_t i = 0; i < size; ++i) {
    hash ^= bytes[i];
    hash *= 0x100000001b3ULL;
  }
  return hash;
}

TEST(BedGenerator, GoldenHashOfASeededBed) {
  // Guards the bed a seed produces: a change here changes every result, so it
  // must be deliberate (new rule, new stream layout) and noted in docs/.
  const std::vector<Sphere> bed = make_bed(0.3, 10000, 2024);
  EXPECT_EQ(fnv1a(bed.data(), bed.size() * sizeof(Sphere)), 0x6126f0e6339987adULL)
      << std::hex << fnv1a(bed.data(), bed.size() * sizeof(Sphere));
}

TEST(BedGenerator, MemoryDoesNotGrowWithTheBed) {
  BedParameters parameters;
  parameters.sigma_r = 0.3;
  BedGenerator generator(parameters, RandomStream(13, StreamPurpose::BedDraws));
  std::size_t largest = 0;
  for (int i = 0; i < 200000; ++i) {
    generator.next();
    largest = std::max(largest, generator.neighbourhood().size());
  }
  // The lookahead plus the few spheres a new one can reach.
  EXPECT_LE(largest, kBedLookahead + 8);
}

TEST(BedGenerator, AdversarialParametersEndWithAClearError) {
  // Elevations spread over 10^4 diameters: about one draw in 10^4 reaches
  // the previous sphere. The bounded loop must stop and say why.
  BedParameters parameters;
  parameters.elevation_sd_ratio = 1e4;
  parameters.dead_end_draws = 100;
  parameters.max_draws_per_sphere = 2000;
  BedGenerator generator(parameters, RandomStream(14, StreamPurpose::BedDraws));
  try {
    for (int i = 0; i < 1000; ++i) generator.next();
    FAIL() << "expected LimitError";
  } catch (const LimitError& e) {
    EXPECT_NE(std::string(e.what()).find("max_draws_per_sphere"), std::string::npos) << e.what();
  }
}

TEST(BedGenerator, InvalidParametersAreRejected) {
  auto make = [](BedParameters p) { BedGenerator(p, RandomStream(1, StreamPurpose::BedDraws)); };
  BedParameters p;
  p.sigma_r = 0.31;
  EXPECT_THROW(make(p), InputError);
  p.sigma_r = -0.01;
  EXPECT_THROW(make(p), InputError);
  p.sigma_r = std::nan("");
  EXPECT_THROW(make(p), InputError);
  p = BedParameters{};
  p.mean_diameter = 0.0;
  EXPECT_THROW(make(p), InputError);
  p = BedParameters{};
  p.elevation_sd_ratio = -1.0;
  EXPECT_THROW(make(p), InputError);
  p = BedParameters{};
  p.dead_end_draws = p.max_draws_per_sphere + 1;
  EXPECT_THROW(make(p), InputError);
}

}  // namespace
}  // namespace saltbed
