// The cluster-robust standard error of a mean (clustered_mean.hpp) against
// its two closed-form limits and a simulated correlated ensemble.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "saltbed/ensemble/clustered_mean.hpp"
#include "saltbed/ensemble/running_stats.hpp"
#include "saltbed/random_stream.hpp"

namespace saltbed {
namespace {

TEST(ClusteredMean, ClustersOfOneGiveTheIndependentStandardError) {
  RandomStream stream(5, StreamPurpose::Experiment, 1);
  ClusteredMean clustered;
  RunningStats plain;
  for (std::uint64_t k = 0; k < 500; ++k) {
    const double x = 3.0 + 2.0 * stream.next_normal();
    clustered.add(k, x);
    plain.add(x);
  }
  EXPECT_EQ(clustered.clusters(), 500u);
  EXPECT_NEAR(clustered.mean(), plain.mean(), 1e-12);
  EXPECT_NEAR(clustered.standard_error(), plain.standard_error(), 1e-12);
}

TEST(ClusteredMean, IdenticalValuesInAClusterCountOnce) {
  // Cluster k holds its value c_k 40 times: the mean is known only as well
  // as K values are, sd(c) / sqrt(K), not as 40 K values.
  RandomStream stream(5, StreamPurpose::Experiment, 2);
  ClusteredMean clustered;
  RunningStats cluster_values;
  for (std::uint64_t k = 0; k < 50; ++k) {
    const double c = stream.next_normal();
    cluster_values.add(c);
    for (int i = 0; i < 40; ++i) clustered.add(k, c);
  }
  EXPECT_NEAR(clustered.standard_error(), cluster_values.standard_error(), 1e-12);
}

TEST(ClusteredMean, CoversTheTrueMeanOfCorrelatedClusters) {
  // 400 ensembles of 50 clusters of 30 AR(1) values (phi = 0.6, mean 0):
  // the clustered error covers the true mean at about the nominal rate
  // (95 % within 1.96 se, +-4 % for 400 ensembles and the t-tail of 49
  // degrees of freedom), the independent one far less often.
  constexpr double kPhi = 0.6;
  int covered = 0, covered_plain = 0;
  constexpr int kEnsembles = 400;
  for (int e = 0; e < kEnsembles; ++e) {
    RandomStream stream(9, StreamPurpose::Experiment, 3, static_cast<std::uint64_t>(e));
    ClusteredMean clustered;
    RunningStats plain;
    for (std::uint64_t k = 0; k < 50; ++k) {
      double x = stream.next_normal() / std::sqrt(1.0 - kPhi * kPhi);
      for (int i = 0; i < 30; ++i) {
        clustered.add(k, x);
        plain.add(x);
        x = kPhi * x + stream.next_normal();
      }
    }
    covered += std::abs(clustered.mean()) < 1.96 * clustered.standard_error();
    covered_plain += std::abs(plain.mean()) < 1.96 * plain.standard_error();
  }
  const double share = covered / static_cast<double>(kEnsembles);
  EXPECT_GT(share, 0.91);
  EXPECT_LT(share, 0.99);
  EXPECT_LT(covered_plain / static_cast<double>(kEnsembles), 0.8);
}

TEST(ClusteredMean, BelowTwoClustersThereIsNoError) {
  ClusteredMean one;
  one.add(3, 1.0);
  one.add(3, 2.0);
  EXPECT_TRUE(std::isnan(one.standard_error()));
  EXPECT_TRUE(std::isnan(ClusteredMean{}.mean()));
}

}  // namespace
}  // namespace saltbed
