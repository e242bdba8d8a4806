// Tests of the dense output of a flight step: the quintic Hermite
// interpolant and the bounds the contact search relies on.

#include <gtest/gtest.h>

#include <cmath>

#include "saltbed/flight/flight_step.hpp"

namespace saltbed {
namespace {

using Eigen::Vector2d;

// A step whose end data come from a known quintic per axis.
struct Quintic {
  double c[6];
  double p(double t) const {
    double v = c[5];
    for (int k = 4; k >= 0; --k) v = v * t + c[k];
    return v;
  }
  double dp(double t) const {
    double v = 5 * c[5];
    for (int k = 4; k >= 1; --k) v = v * t + k * c[k];
    return v;
  }
  double ddp(double t) const {
    double v = 20 * c[5];
    for (int k = 4; k >= 2; --k) v = v * t + k * (k - 1) * c[k];
    return v;
  }
};

FlightStep step_from(const Quintic& x, const Quintic& y, double t0, double t1) {
  FlightStep step;
  step.t0 = t0;
  step.t1 = t1;
  step.start.position = Vector2d(x.p(t0), y.p(t0));
  step.start.velocity = Vector2d(x.dp(t0), y.dp(t0));
  step.start_rate.acceleration = Vector2d(x.ddp(t0), y.ddp(t0));
  step.end.position = Vector2d(x.p(t1), y.p(t1));
  step.end.velocity = Vector2d(x.dp(t1), y.dp(t1));
  step.end_rate.acceleration = Vector2d(x.ddp(t1), y.ddp(t1));
  return step;
}

TEST(FlightStep, ReproducesAnyQuinticExactly) {
  const Quintic x{{0.3, -1.0, 2.0, 0.5, -0.7, 0.2}};
  const Quintic y{{1.0, 0.4, -4.9, 0.1, 0.3, -0.05}};
  const StepPath path(step_from(x, y, 0.5, 1.7));
  for (int k = 0; k <= 20; ++k) {
    const double t = 0.5 + 1.2 * k / 20.0;
    EXPECT_NEAR(path.position(t).x(), x.p(t), 1e-12);
    EXPECT_NEAR(path.position(t).y(), y.p(t), 1e-12);
    EXPECT_NEAR(path.velocity(t).x(), x.dp(t), 1e-11);
    EXPECT_NEAR(path.velocity(t).y(), y.dp(t), 1e-11);
  }
}

TEST(FlightStep, AccelerationBoundIsAnUpperBoundAndTight) {
  const Quintic x{{0.0, 1.0, 3.0, -8.0, 2.0, 1.0}};
  const Quintic y{{0.0, 0.0, -4.9, 6.0, -3.0, 0.5}};
  const StepPath path(step_from(x, y, 0.0, 1.0));
  double sampled = 0.0;
  for (int k = 0; k <= 10000; ++k) {
    const double t = k / 10000.0;
    sampled = std::max(sampled, std::hypot(x.ddp(t), y.ddp(t)));
  }
  const double bound = path.max_acceleration(0.0, 1.0);
  EXPECT_GE(bound, sampled * (1 - 1e-12));
  // Combining the axes' maxima can overestimate, by at most sqrt(2).
  EXPECT_LE(bound, sampled * std::sqrt(2.0) * (1 + 1e-12));
}

TEST(FlightStep, ApexInsideTheStep) {
  // A ballistic arc whose top lies inside the step.
  const Quintic x{{0.0, 1.0, 0.0, 0.0, 0.0, 0.0}};
  const Quintic y{{0.0, 2.0, -4.9, 0.0, 0.0, 0.0}};
  const StepPath path(step_from(x, y, 0.0, 0.4));
  double when = 0.0;
  const double top = path.highest_y(&when);
  EXPECT_NEAR(when, 2.0 / 9.8, 1e-12);
  EXPECT_NEAR(top, 2.0 * 2.0 / (2 * 9.8), 1e-12);
}

}  // namespace
}  // namespace saltbed
