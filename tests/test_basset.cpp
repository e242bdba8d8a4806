// The Basset history integral against analytic cases: linear u_r, a step,
// the exponential tail, and RK-stage evaluation between stored points.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "saltbed/error.hpp"
#include "saltbed/forces/basset.hpp"

namespace saltbed {
namespace {

constexpr double kD = 0.5e-3, kRho = 1000.0, kNu = 1e-6;

BassetHistory make(double window, double impact = 1e-6) {
  BassetOptions options;
  options.window = window;
  options.impact_duration = impact;
  return BassetHistory(kD, kRho, kNu, options);
}

TEST(Basset, Prefactor) {
  const BassetHistory h = make(1.0);
  EXPECT_NEAR(h.prefactor(), 1.5 * kD * kD * std::sqrt(std::numbers::pi * kRho * kRho * kNu),
              1e-15);
}

TEST(Basset, LinearRelativeVelocityIsExact) {
  // u_r = a tau: integral = 2 a sqrt(t), for any (non-uniform) commit times
  // since piecewise linear is exact for a line.
  const Eigen::Vector2d a(0.3, -0.1);
  BassetHistory h = make(10.0);  // everything in the window
  h.reset(0.0, Eigen::Vector2d::Zero());
  double t = 0.0;
  for (int i = 1; i <= 200; ++i) {
    t += 1e-4 * (1.0 + 0.5 * std::sin(i));
    h.commit(t, a * t);
  }
  for (double extra : {0.0, 3e-5, 1e-3}) {  // RK stage past the last point
    const double te = t + extra;
    const Eigen::Vector2d got = h.integral(te, a * te);
    EXPECT_NEAR(got.x(), 2 * a.x() * std::sqrt(te), 1e-12);
    EXPECT_NEAR(got.y(), 2 * a.y() * std::sqrt(te), 1e-12);
    EXPECT_NEAR(h.force(te, a * te).x(), h.prefactor() * got.x(), 1e-18);
  }
}

TEST(Basset, TailKeepsLinearCaseAccurate) {
  // Same case with a short window: most of the history is in the
  // exponential tail; relative error of the kernel there is < 1e-5.
  const double a = 0.2;
  const double window = 2e-3;
  BassetHistory h = make(window);
  h.reset(0.0, Eigen::Vector2d::Zero());
  double t = 0.0;
  const double dt = 1e-4;
  for (int i = 1; i <= 5000; ++i) {
    t = i * dt;
    h.commit(t, Eigen::Vector2d(a * t, 0.0));
  }
  EXPECT_LT(h.window_points(), 25u);  // window of 2e-3 s at 1e-4 s steps
  const double exact = 2 * a * std::sqrt(t);
  EXPECT_NEAR(h.integral(t, Eigen::Vector2d(a * t, 0.0)).x(), exact, 1e-5 * exact);
}

TEST(Basset, TailKernelAccuracy) {
  const double window = 0.01;
  const BassetHistory h = make(window);
  double worst = 0.0;
  for (int i = 0; i <= 400; ++i) {
    const double s = window * std::pow(1e4, i / 400.0);
    worst = std::max(worst, std::abs(h.tail_kernel(s) * std::sqrt(s) - 1.0));
  }
  EXPECT_LT(worst, 1e-5);
  for (int i = 0; i <= 400; ++i) {
    const double s = window * std::pow(1e6, i / 400.0);
    worst = std::max(worst, std::abs(h.tail_kernel(s) * std::sqrt(s) - 1.0));
  }
  EXPECT_LT(worst, 5e-5);
}

TEST(Basset, StepJump) {
  // A jump Delta at tau = 0: integral Delta / sqrt(t), up to the ramp over
  // the impact duration delta: relative delta / (4 t).
  const double delta = 1e-6;
  const Eigen::Vector2d jump(-0.05, 0.12);
  for (double window : {10.0, 1e-3}) {  // in the window, and folded into the tail
    BassetHistory h = make(window, delta);
    h.reset(0.0, Eigen::Vector2d::Zero());
    h.jump(0.0, jump);
    double t = 0.0;
    for (int i = 1; i <= 100; ++i) {
      t = i * 1e-4;
      h.commit(t, jump);
    }
    const Eigen::Vector2d got = h.integral(t, jump);
    const double tolerance = delta / (4 * t) + 2e-5;
    EXPECT_NEAR(got.x(), jump.x() / std::sqrt(t), tolerance * std::abs(jump.x() / std::sqrt(t)));
    EXPECT_NEAR(got.y(), jump.y() / std::sqrt(t), tolerance * std::abs(jump.y() / std::sqrt(t)));
  }
  // Finite right at the impact: 2 Delta / sqrt(delta).
  BassetHistory h = make(1.0, delta);
  h.reset(0.5, Eigen::Vector2d::Zero());
  h.jump(0.5, jump);
  EXPECT_NEAR(h.integral(0.5, jump).x(), 2 * jump.x() / std::sqrt(delta), 1e-9);
}

TEST(Basset, ImpactAndFlightPartsCancel) {
  // u_r jumps by Delta and relaxes linearly back to 0 over T: afterwards the
  // total change is 0 and the integral decays (both parts counted).
  const double delta_u = 0.1, relax = 5e-3;
  BassetHistory h = make(1.0);
  h.reset(0.0, Eigen::Vector2d::Zero());
  h.jump(0.0, Eigen::Vector2d(delta_u, 0));
  for (int i = 1; i <= 50; ++i) {
    const double t = i * relax / 50;
    h.commit(t, Eigen::Vector2d(delta_u * (1 - t / relax), 0));
  }
  const double late = 0.5;
  const double with_both = h.integral(late, Eigen::Vector2d::Zero()).x();
  EXPECT_LT(std::abs(with_both), 0.01 * delta_u / std::sqrt(late));
}

// The tail's factors exp(-x) and -expm1(-x)/x are Taylor polynomials up to
// kSeriesLimit: there they agree with the library's functions to rounding
// (2 ulp, the polynomial's and the library's own rounding), and above it
// they are those functions.
TEST(Basset, SeriesFactorsAgreeWithTheLibraryToRounding) {
  constexpr double kUlp = 2.220446049250313e-16;  // 2^-52
  double worst_decay = 0.0, worst_mean = 0.0;
  for (int i = 0; i <= 4000; ++i) {
    const double x = kSeriesLimit * i / 2000.0;  // 0 to twice the limit
    worst_decay = std::max(worst_decay, std::abs(basset_decay(x) / std::exp(-x) - 1.0));
    const double mean = x > 0.0 ? -std::expm1(-x) / x : 1.0;
    worst_mean = std::max(worst_mean, std::abs(basset_segment_mean(x) / mean - 1.0));
  }
  EXPECT_LE(worst_decay, 2 * kUlp);
  EXPECT_LE(worst_mean, 2 * kUlp);
  EXPECT_EQ(basset_decay(0.0), 1.0);
  EXPECT_EQ(basset_segment_mean(0.0), 1.0);
  EXPECT_EQ(basset_decay(1.0), std::exp(-1.0));
}

// force() takes the slow modes by their running sums and the fast ones by
// exp: as the time after the last commit crosses a mode's switch
// (lambda_k tau = kSeriesLimit), the integral moves by its change in that
// time only, with no jump from the switch beyond the rounding of the modes'
// sums (measured up to 6e-14 of the integral). A mode counted twice or
// left out at its switch fails this; the series' own accuracy is the test
// above.
TEST(Basset, TailHasNoJumpWhereAModeChangesFromSeriesToExp) {
  const double window = 2e-3;
  BassetHistory h = make(window);
  h.reset(0.0, Eigen::Vector2d::Zero());
  double t = 0.0;
  for (int i = 1; i <= 400; ++i) {
    t = i * 1e-4;
    h.commit(t, Eigen::Vector2d(0.2 * std::sin(40.0 * t), 0.05 * std::cos(25.0 * t)));
  }
  const Eigen::Vector2d u = Eigen::Vector2d(0.2 * std::sin(40.0 * t), 0.05 * std::cos(25.0 * t));
  const double tail_scale = h.integral(t, u).norm();
  int switches = 0;
  for (int k = 0; k < kTailModes; ++k) {
    const double lambda = std::exp(kTailTopNode - (kTailModes - 1 - k) * kTailStep) / window;
    const double tau = kSeriesLimit / lambda;  // the switch of mode k
    if (tau > 1e-3) continue;                  // beyond a step
    ++switches;
    const double below = tau * (1.0 - 1e-12), above = tau * (1.0 + 1e-12);
    const Eigen::Vector2d a = h.integral(t + below, u), b = h.integral(t + above, u);
    EXPECT_LT((b - a).norm(), 5e-13 * tail_scale) << "mode " << k;
  }
  EXPECT_GE(switches, 10);
}

TEST(Basset, BadUse) {
  BassetHistory h = make(1.0);
  h.reset(1.0, Eigen::Vector2d::Zero());
  EXPECT_THROW(h.commit(0.5, Eigen::Vector2d::Zero()), InputError);
  EXPECT_THROW(h.jump(2.0, Eigen::Vector2d::Zero()), InputError);
  EXPECT_THROW((void)h.force(0.5, Eigen::Vector2d::Zero()), InputError);
  EXPECT_THROW(BassetHistory(0.0, kRho, kNu), InputError);
}

}  // namespace
}  // namespace saltbed
