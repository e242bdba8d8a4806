// C_D(Re) for the three drag laws: Stokes limit, published values, and a
// finite C_D Re at Re = 0.

#include <gtest/gtest.h>

#include <cmath>

#include "saltbed/error.hpp"
#include "saltbed/forces/drag_law.hpp"

namespace saltbed {
namespace {

constexpr DragLaw kLaws[] = {DragLaw::Yen, DragLaw::SchillerNaumann, DragLaw::CliftGauvin};

TEST(DragLaw, StokesLimit) {
  for (DragLaw law : kLaws) {
    EXPECT_NEAR(drag_coefficient(law, 1e-3) * 1e-3 / 24.0, 1.0, 1e-2);
    EXPECT_EQ(drag_coefficient_times_reynolds(law, 0.0), 24.0);
    // Tends to 24/Re: the relative excess shrinks with Re.
    double last = 1.0;
    for (double re = 1e-1; re > 1e-9; re /= 10) {
      const double excess = drag_coefficient(law, re) * re / 24.0 - 1.0;
      EXPECT_GT(excess, 0.0);
      EXPECT_LT(excess, last);
      last = excess;
    }
    EXPECT_LT(last, 1e-4);
    EXPECT_TRUE(std::isinf(drag_coefficient(law, 0.0)));
  }
}

TEST(DragLaw, FormulaValues) {
  // Hand evaluations of each formula (4 significant digits or better).
  EXPECT_NEAR(drag_coefficient(DragLaw::Yen, 1.0), 28.008 - 0.208 / 10001.0, 1e-9);
  EXPECT_NEAR(drag_coefficient(DragLaw::Yen, 100.0), 0.24 * 4.2 - 0.208 / 1001.0, 1e-12);
  EXPECT_NEAR(drag_coefficient(DragLaw::Yen, 1e4), 0.0024 * 186.0 - 0.208 / 101.0, 1e-12);
  EXPECT_NEAR(drag_coefficient(DragLaw::SchillerNaumann, 1.0), 27.6, 1e-12);
  EXPECT_NEAR(drag_coefficient(DragLaw::SchillerNaumann, 100.0), 1.0917, 1e-4);
  EXPECT_NEAR(drag_coefficient(DragLaw::SchillerNaumann, 1e4), 0.44, 1e-12);
  EXPECT_NEAR(drag_coefficient(DragLaw::CliftGauvin, 1.0), 27.6 + 0.42 / 42501.0, 1e-9);
  EXPECT_NEAR(drag_coefficient(DragLaw::CliftGauvin, 100.0), 1.0938, 1e-4);
  EXPECT_NEAR(drag_coefficient(DragLaw::CliftGauvin, 1e4), 0.4167, 2e-4);
}

TEST(DragLaw, StandardDragCurve) {
  // The standard curve of a smooth sphere (Clift, Grace & Weber 1978,
  // Table 5.2 ranges: C_D(100) = 1.09, C_D(1e4) = 0.41): every law within
  // 10 % there.
  for (DragLaw law : kLaws) {
    EXPECT_NEAR(drag_coefficient(law, 100.0), 1.09, 0.109);
    EXPECT_NEAR(drag_coefficient(law, 1e4), 0.41, 0.041);
  }
}

TEST(DragLaw, ProductMatchesCoefficient) {
  for (DragLaw law : kLaws) {
    for (double re : {1e-6, 0.3, 7.0, 250.0, 999.0, 1001.0, 3e4}) {
      EXPECT_NEAR(drag_coefficient_times_reynolds(law, re), drag_coefficient(law, re) * re,
                  1e-12 * drag_coefficient_times_reynolds(law, re));
    }
  }
  EXPECT_THROW(drag_coefficient(DragLaw::Yen, -1.0), InputError);
}

}  // namespace
}  // namespace saltbed
