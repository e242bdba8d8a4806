// Tests of the keyed random streams: reproducibility, independence of keys,
// and the distribution of the project's own normal variates.

#include <gtest/gtest.h>

#include <cmath>

#include "saltbed/ensemble/running_stats.hpp"
#include "saltbed/random_stream.hpp"

namespace saltbed {
namespace {

TEST(RandomStream, SameKeyGivesSameSequence) {
  RandomStream a(42, StreamPurpose::BedDraws, 3, 7);
  RandomStream b(42, StreamPurpose::BedDraws, 3, 7);
  for (int i = 0; i < 1000; ++i) ASSERT_EQ(a.next_u64(), b.next_u64()) << "word " << i;
}

TEST(RandomStream, EveryKeyComponentChangesTheSequence) {
  const std::uint64_t base = RandomStream(42, StreamPurpose::BedDraws, 3, 7).next_u64();
  EXPECT_NE(base, RandomStream(43, StreamPurpose::BedDraws, 3, 7).next_u64());
  EXPECT_NE(base, RandomStream(42, StreamPurpose::SectionDraws, 3, 7).next_u64());
  EXPECT_NE(base, RandomStream(42, StreamPurpose::BedDraws, 4, 7).next_u64());
  EXPECT_NE(base, RandomStream(42, StreamPurpose::BedDraws, 3, 8).next_u64());
}

TEST(RandomStream, KnownAnswerOfPhilox) {
  // Philox4x64-10 with key (0, 0) and counter (0, 0, 0, 0): the first word of
  // Random123's published known-answer vector (kat_vectors, philox4x64_10).
  RandomStream stream(0, static_cast<StreamPurpose>(0), 0, 0);
  EXPECT_EQ(stream.next_u64(), 0x16554d9eca36314cULL);
}

TEST(RandomStream, UniformsLieInTheOpenUnitInterval) {
  RandomStream stream(5, StreamPurpose::Experiment);
  RunningStats stats;
  for (int i = 0; i < 200000; ++i) {
    const double u = stream.next_uniform();
    ASSERT_GT(u, 0.0);
    ASSERT_LT(u, 1.0);
    stats.add(u);
  }
  // Mean 1/2 and variance 1/12; 5 standard errors.
  EXPECT_NEAR(stats.mean(), 0.5, 5.0 * std::sqrt(1.0 / 12.0 / 200000));
  EXPECT_NEAR(stats.variance(), 1.0 / 12.0, 5.0 * std::sqrt(1.0 / 180.0 / 200000));
}

TEST(RandomStream, NormalsHaveUnitMomentsAndStayInsideTheirBound) {
  constexpr int kSamples = 1000000;
  RandomStream stream(11, StreamPurpose::Experiment);
  RunningStats stats;
  double third = 0.0;
  double fourth = 0.0;
  for (int i = 0; i < kSamples; ++i) {
    const double z = stream.next_normal();
    ASSERT_LE(std::abs(z), kMaxNormalDeviate);
    stats.add(z);
    third += z * z * z;
    fourth += z * z * z * z;
  }
  // Standard errors of mean, variance, skewness and kurtosis for N(0, 1):
  // 1, sqrt(2), sqrt(6) and sqrt(24) over sqrt(N); 5 of them each.
  const double root_n = std::sqrt(static_cast<double>(kSamples));
  EXPECT_NEAR(stats.mean(), 0.0, 5.0 / root_n);
  EXPECT_NEAR(stats.variance(), 1.0, 5.0 * std::sqrt(2.0) / root_n);
  EXPECT_NEAR(third / kSamples, 0.0, 5.0 * std::sqrt(15.0) / root_n);
  EXPECT_NEAR(fourth / kSamples, 3.0, 5.0 * std::sqrt(96.0) / root_n);
}

TEST(RandomStream, MaxNormalDeviateBoundsTheSmallestUniform) {
  // The smallest uniform the stream can return is 2^-54; the bound must
  // cover the Box-Muller radius it produces.
  EXPECT_GE(kMaxNormalDeviate, std::sqrt(-2.0 * std::log(0x1.0p-54)));
}

}  // namespace
}  // namespace saltbed
