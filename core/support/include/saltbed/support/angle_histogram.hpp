#pragma once
// The histogram of impact angles (eq. 4) that summary.json reports and the
// models figure draws: kAngleBins bins of 5 degrees over [-90, 90] degrees,
// an angle beyond either end counted in the end bin.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "saltbed/angles.hpp"

namespace saltbed {

inline constexpr int kAngleBins = 36;
inline constexpr double kAngleBinDegrees = 180.0 / kAngleBins;

struct AngleHistogram {
  std::vector<double> edges_degrees;  // kAngleBins + 1 edges
  std::vector<std::uint64_t> counts = std::vector<std::uint64_t>(kAngleBins, 0);

  AngleHistogram() {
    for (int k = 0; k <= kAngleBins; ++k) edges_degrees.push_back(-90.0 + k * kAngleBinDegrees);
  }
  void add(double alpha) {  // rad
    const int bin = static_cast<int>(std::floor((degrees(alpha) + 90.0) / kAngleBinDegrees));
    counts[static_cast<std::size_t>(std::clamp(bin, 0, kAngleBins - 1))] += 1;
  }
};

}  // namespace saltbed
