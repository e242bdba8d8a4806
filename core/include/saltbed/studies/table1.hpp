#pragma once
// The paper's Table 1: the bed parameter l / d_mean, the mean x-distance of
// adjacent bed-sphere centres (eq. 5), against sigma_r / r_mean, found by
// building beds of many spheres (the paper used beds of 10 000).

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "saltbed/bed/bed_parameters.hpp"
#include "saltbed/bed/bed_statistics.hpp"

namespace saltbed {

struct PaperTable1Entry {
  double sigma_r;   // sigma_r / r_mean
  double l_over_d;  // l / d_mean as printed in the paper
};

// The five rows of the paper's Table 1.
std::span<const PaperTable1Entry> paper_table1();

// The paper's l / d_mean for this sigma_r, if the paper lists it.
std::optional<double> paper_l_over_d(double sigma_r);

struct Table1Options {
  std::uint64_t particles = 10000;  // spheres per bed, >= 2
  std::uint64_t beds = 16;          // independent beds per sigma_r, >= 2
  std::uint64_t seed = 1;
  unsigned threads = 0;             // 0: all cores; results do not depend on it
  BedParameters bed;                // sigma_r is overridden per row
  void validate() const;
};

struct Table1Row {
  double sigma_r = 0.0;
  double l_over_d = 0.0;  // mean over beds of (mean dx of the bed) / d_mean
  double standard_error = 0.0;  // standard error of l_over_d over the independent beds
  std::optional<double> paper;
  BedStatistics statistics;  // all beds of the row together
};

// One row: `beds` independent beds of `particles` spheres. Bed k uses the
// random stream (seed, BedDraws, k, bits of sigma_r), so a row does not
// depend on which other rows are computed or on the thread count.
Table1Row compute_table1_row(double sigma_r, const Table1Options& options);

std::vector<Table1Row> compute_table1(std::span<const double> sigma_values,
                                      const Table1Options& options);

}  // namespace saltbed
