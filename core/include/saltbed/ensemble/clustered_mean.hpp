#pragma once
// The mean of values that come in clusters, with its cluster-robust
// standard error. The hops of one trajectory are correlated (each starts
// with the velocity and spin its impact left), so the standard error of
// independent values understates how well an ensemble's mean hop is known:
// on the default scene by a factor of 1.6 for hop length (docs/models.md).
// Trajectories are independent, so the sandwich estimator over trajectories
// (Liang & Zeger 1986; the "batch means" of one batch per trajectory) is
//
//   var(mean) = K / (K - 1) * sum_k (S_k - n_k mean)^2 / N^2,
//
// with K clusters, S_k and n_k the sum and count of cluster k, N = sum n_k.

#include <cstdint>
#include <map>

namespace saltbed {

class ClusteredMean {
 public:
  void add(std::uint64_t cluster, double value);
  std::uint64_t count() const { return count_; }
  std::uint64_t clusters() const { return clusters_.size(); }
  // NaN without values.
  double mean() const;
  // The cluster-robust standard error of the mean; NaN below two clusters.
  double standard_error() const;

 private:
  struct Cluster {
    std::uint64_t count = 0;
    double sum = 0.0;
  };
  std::map<std::uint64_t, Cluster> clusters_;
  std::uint64_t count_ = 0;
  double sum_ = 0.0;
};

}  // namespace saltbed
