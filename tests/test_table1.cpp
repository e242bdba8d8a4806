// Table 1 of the paper: l / d_mean for sigma_r / r_mean = 0, 0.1, 0.2, 0.25
// and 0.3 is 0.90, 0.90, 0.90, 0.91, 0.92, from beds of 10 000 spheres.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "saltbed/error.hpp"
#include "saltbed/studies/table1.hpp"

namespace saltbed {
namespace {

// The paper prints two decimals: its value stands for an interval of
// half-width 0.005 around it.
constexpr double kPaperRounding = 0.005;
// Required precision of our estimate (issue: standard error below 0.002).
constexpr double kMaxStandardError = 0.002;
// Agreement is judged at 3 standard errors.
constexpr double kSigmas = 3.0;

Table1Options paper_options() {
  Table1Options options;
  options.particles = 10000;  // the paper's bed size
  options.beds = 32;
  options.seed = 20240611;
  options.threads = 2;
  return options;
}

TEST(Table1, ReproducesThePaper) {
  std::vector<double> sigmas;
  for (const PaperTable1Entry& entry : paper_table1()) sigmas.push_back(entry.sigma_r);
  const std::vector<Table1Row> rows = compute_table1(sigmas, paper_options());
  ASSERT_EQ(rows.size(), 5u);
  for (const Table1Row& row : rows) {
    SCOPED_TRACE("sigma_r = " + std::to_string(row.sigma_r) + ", l/d = " +
                 std::to_string(row.l_over_d) + " +- " + std::to_string(row.standard_error));
    ASSERT_TRUE(row.paper.has_value());
    EXPECT_LT(row.standard_error, kMaxStandardError);
    // The paper's rounded value is consistent with ours.
    EXPECT_LE(std::abs(row.l_over_d - *row.paper), kPaperRounding + kSigmas * row.standard_error);
    // And ours rounds to it, unless our estimate lies within 3 standard
    // errors of a rounding boundary (x.xx5), where either neighbour is
    // statistically the same answer. At sigma_r = 0.3 the converged value is
    // 0.9152 (4 10^7 spheres), 0.0002 from such a boundary; see docs/bed.md.
    const double to_boundary =
        std::abs(row.l_over_d * 100.0 - (std::floor(row.l_over_d * 100.0) + 0.5)) / 100.0;
    if (to_boundary > kSigmas * row.standard_error) {
      EXPECT_EQ(std::lround(row.l_over_d * 100.0), std::lround(*row.paper * 100.0));
    }
  }
}

TEST(Table1, LGrowsWithTheSpreadOfRadii) {
  // Table 1's trend: wider radius distributions space the centres further.
  Table1Options options = paper_options();
  const std::vector<double> sigmas = {0.0, 0.3};
  const std::vector<Table1Row> rows = compute_table1(sigmas, options);
  EXPECT_GT(rows[1].l_over_d - rows[0].l_over_d,
            kSigmas * std::hypot(rows[0].standard_error, rows[1].standard_error));
}

TEST(Table1, RowDoesNotDependOnThreadsOrOtherRows) {
  Table1Options options;
  options.particles = 2000;
  options.beds = 6;
  options.threads = 1;
  const Table1Row alone = compute_table1_row(0.2, options);
  options.threads = 2;
  const std::vector<double> sigmas = {0.1, 0.2};
  const std::vector<Table1Row> rows = compute_table1(sigmas, options);
  EXPECT_EQ(alone.l_over_d, rows[1].l_over_d);
  EXPECT_EQ(alone.standard_error, rows[1].standard_error);
  EXPECT_EQ(alone.statistics.draws, rows[1].statistics.draws);
}

TEST(Table1, PaperValuesAreListed) {
  EXPECT_EQ(paper_l_over_d(0.25), 0.91);
  EXPECT_EQ(paper_l_over_d(0.3), 0.92);
  EXPECT_FALSE(paper_l_over_d(0.15).has_value());
}

TEST(Table1, RejectsTooFewSpheresOrBeds) {
  Table1Options options;
  options.particles = 1;
  EXPECT_THROW(compute_table1_row(0.1, options), InputError);
  options.particles = 100;
  options.beds = 1;
  EXPECT_THROW(compute_table1_row(0.1, options), InputError);
  options.beds = 4;
  EXPECT_THROW(compute_table1_row(0.35, options), InputError);
}

}  // namespace
}  // namespace saltbed
