#include "saltbed/ensemble/clustered_mean.hpp"

#include <cmath>
#include <limits>

namespace saltbed {

void ClusteredMean::add(std::uint64_t cluster, double value) {
  Cluster& c = clusters_[cluster];
  ++c.count;
  c.sum += value;
  ++count_;
  sum_ += value;
}

double ClusteredMean::mean() const {
  return count_ > 0 ? sum_ / static_cast<double>(count_)
                    : std::numeric_limits<double>::quiet_NaN();
}

double ClusteredMean::standard_error() const {
  const double k = static_cast<double>(clusters_.size());
  if (clusters_.size() < 2) return std::numeric_limits<double>::quiet_NaN();
  const double m = mean();
  double squares = 0.0;
  for (const auto& [id, c] : clusters_) {
    const double residual = c.sum - static_cast<double>(c.count) * m;
    squares += residual * residual;
  }
  const double n = static_cast<double>(count_);
  return std::sqrt(k / (k - 1.0) * squares) / n;
}

}  // namespace saltbed
