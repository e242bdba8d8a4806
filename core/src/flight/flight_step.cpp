#include "saltbed/flight/flight_step.hpp"

#include <algorithm>
#include <cmath>

namespace saltbed {

StepPath::StepPath(const FlightStep& step) : step_(step), h_(step.t1 - step.t0) {
  // Quintic Hermite on s in [0, 1] with p, h v, h^2 a given at both ends.
  const double h = h_;
  for (int axis = 0; axis < 2; ++axis) {
    const double p0 = step.start.position[axis];
    const double v0 = h * step.start.velocity[axis];
    const double a0 = h * h * step.start_rate.acceleration[axis];
    const double p1 = step.end.position[axis];
    const double v1 = h * step.end.velocity[axis];
    const double a1 = h * h * step.end_rate.acceleration[axis];
    coefficients_(axis, 0) = p0;
    coefficients_(axis, 1) = v0;
    coefficients_(axis, 2) = 0.5 * a0;
    coefficients_(axis, 3) = 10.0 * (p1 - p0) - 6.0 * v0 - 4.0 * v1 - 1.5 * a0 + 0.5 * a1;
    coefficients_(axis, 4) = -15.0 * (p1 - p0) + 8.0 * v0 + 7.0 * v1 + 1.5 * a0 - a1;
    coefficients_(axis, 5) = 6.0 * (p1 - p0) - 3.0 * v0 - 3.0 * v1 - 0.5 * a0 + 0.5 * a1;
  }
}

Eigen::Vector2d StepPath::position(double t) const {
  const double s = h_ > 0.0 ? (t - step_.t0) / h_ : 0.0;
  Eigen::Vector2d p = coefficients_.col(5);
  for (int k = 4; k >= 0; --k) p = p * s + coefficients_.col(k);
  return p;
}

Eigen::Vector2d StepPath::velocity(double t) const {
  if (!(h_ > 0.0)) return step_.start.velocity;
  const double s = (t - step_.t0) / h_;
  Eigen::Vector2d v = 5.0 * coefficients_.col(5);
  for (int k = 4; k >= 1; --k) v = v * s + static_cast<double>(k) * coefficients_.col(k);
  return v / h_;
}

double StepPath::max_acceleration(double t0, double t1) const {
  if (!(h_ > 0.0)) return step_.start_rate.acceleration.norm();
  const double s0 = std::clamp((t0 - step_.t0) / h_, 0.0, 1.0);
  const double s1 = std::clamp((t1 - step_.t0) / h_, 0.0, 1.0);
  double squared = 0.0;
  for (int axis = 0; axis < 2; ++axis) {
    // p''(s) = 2 c2 + 6 c3 s + 12 c4 s^2 + 20 c5 s^3: its extremes on
    // [s0, s1] are at the ends or at the roots of p'''(s) = 6 c3 + 24 c4 s + 60 c5 s^2.
    const auto& c = coefficients_.row(axis);
    auto second = [&](double s) {
      return 2.0 * c(2) + s * (6.0 * c(3) + s * (12.0 * c(4) + s * 20.0 * c(5)));
    };
    double worst = std::max(std::abs(second(s0)), std::abs(second(s1)));
    const double qa = 60.0 * c(5);
    const double qb = 24.0 * c(4);
    const double qc = 6.0 * c(3);
    if (qa != 0.0) {
      const double disc = qb * qb - 4.0 * qa * qc;
      if (disc >= 0.0) {
        for (double sign : {-1.0, 1.0}) {
          const double s = (-qb + sign * std::sqrt(disc)) / (2.0 * qa);
          if (s > s0 && s < s1) worst = std::max(worst, std::abs(second(s)));
        }
      }
    } else if (qb != 0.0) {
      const double s = -qc / qb;
      if (s > s0 && s < s1) worst = std::max(worst, std::abs(second(s)));
    }
    squared += worst * worst;
  }
  return std::sqrt(squared) / (h_ * h_);
}

std::pair<double, double> StepPath::x_range(double t0, double t1) const {
  // Samples, widened on each side by what the path can travel between two
  // of them: |x(t) - x(t_k)| <= (|v_x(t_k)| + a_max delta) delta.
  constexpr int kSamples = 16;
  const double delta = (t1 - t0) / kSamples;
  const double a_max = max_acceleration(t0, t1);
  double lo = position(t0).x();
  double hi = lo;
  double widen = 0.0;
  for (int k = 0; k <= kSamples; ++k) {
    const double t = t0 + delta * k;
    const double x = position(t).x();
    lo = std::min(lo, x);
    hi = std::max(hi, x);
    widen = std::max(widen, (std::abs(velocity(t).x()) + a_max * delta) * delta);
  }
  return {lo - widen, hi + widen};
}

double StepPath::omega(double t) const {
  if (!(h_ > 0.0)) return step_.start.omega;
  const double s = (t - step_.t0) / h_;
  return step_.start.omega + s * (step_.end.omega - step_.start.omega);
}

double StepPath::highest_y(double* when) const {
  // The apex inside the step is where v_y changes sign from + to -; v_y is
  // a quartic in s, bracketed by sampling and refined by bisection.
  double best_t = step_.t0;
  double best_y = step_.start.position.y();
  if (step_.end.position.y() > best_y) {
    best_t = step_.t1;
    best_y = step_.end.position.y();
  }
  constexpr int kSamples = 8;  // v_y has at most 4 roots in the step
  double ta = step_.t0;
  double va = velocity(ta).y();
  for (int k = 1; k <= kSamples; ++k) {
    const double tb = step_.t0 + h_ * k / kSamples;
    const double vb = velocity(tb).y();
    if (va > 0.0 && vb <= 0.0) {
      double lo = ta;
      double hi = tb;
      for (int i = 0; i < 60 && hi - lo > 1e-15 * h_; ++i) {
        const double mid = 0.5 * (lo + hi);
        (velocity(mid).y() > 0.0 ? lo : hi) = mid;
      }
      const double y = position(lo).y();
      if (y > best_y) {
        best_y = y;
        best_t = lo;
      }
    }
    ta = tb;
    va = vb;
  }
  if (when) *when = best_t;
  return best_y;
}

}  // namespace saltbed
