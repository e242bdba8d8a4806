#include "saltbed/studies/table1.hpp"

#include <bit>
#include <cmath>
#include <string>

#include "saltbed/bed/bed_generator.hpp"
#include "saltbed/error.hpp"
#include "saltbed/random_stream.hpp"
#include "saltbed/support/parallel.hpp"

namespace saltbed {

namespace {

constexpr PaperTable1Entry kPaperTable1[] = {
    {0.0, 0.90}, {0.1, 0.90}, {0.2, 0.90}, {0.25, 0.91}, {0.3, 0.92}};

// sigma_r values closer than this to a row of the paper are that row; the
// paper prints them with two decimals, so 1e-9 only absorbs input rounding.
constexpr double kSigmaMatchTolerance = 1e-9;

}  // namespace

std::span<const PaperTable1Entry> paper_table1() { return kPaperTable1; }

std::optional<double> paper_l_over_d(double sigma_r) {
  for (const PaperTable1Entry& entry : kPaperTable1) {
    if (std::abs(entry.sigma_r - sigma_r) < kSigmaMatchTolerance) return entry.l_over_d;
  }
  return std::nullopt;
}

void Table1Options::validate() const {
  if (particles < 2) {
    throw InputError("table1 needs at least 2 spheres per bed, got " + std::to_string(particles));
  }
  if (beds < 2) {
    throw InputError("table1 needs at least 2 beds per row to estimate a standard error, got " +
                     std::to_string(beds));
  }
  bed.validate();
}

Table1Row compute_table1_row(double sigma_r, const Table1Options& options) {
  Table1Options row_options = options;
  row_options.bed.sigma_r = sigma_r;
  row_options.validate();

  std::vector<BedStatistics> per_bed(options.beds);
  const std::uint64_t sigma_key = std::bit_cast<std::uint64_t>(sigma_r);
  parallel_for(options.beds, options.threads, [&](std::size_t k) {
    BedGenerator generator(row_options.bed,
                           RandomStream(options.seed, StreamPurpose::BedDraws, k, sigma_key));
    for (std::uint64_t i = 0; i < options.particles; ++i) generator.next();
    per_bed[k] = generator.statistics();
  });

  // l is estimated per bed (eq. 5: the mean dx of that bed); the beds are
  // independent, so their spread gives an honest standard error even though
  // neighbouring dx within a bed are correlated.
  Table1Row row;
  row.sigma_r = sigma_r;
  row.paper = paper_l_over_d(sigma_r);
  RunningStats l_per_bed;
  for (const BedStatistics& bed : per_bed) {
    l_per_bed.add(bed.dx.mean() / row_options.bed.mean_diameter);
    row.statistics.merge(bed);
  }
  row.l_over_d = l_per_bed.mean();
  row.standard_error = l_per_bed.standard_error();
  return row;
}

std::vector<Table1Row> compute_table1(std::span<const double> sigma_values,
                                      const Table1Options& options) {
  std::vector<Table1Row> rows;
  rows.reserve(sigma_values.size());
  for (double sigma_r : sigma_values) rows.push_back(compute_table1_row(sigma_r, options));
  return rows;
}

}  // namespace saltbed
