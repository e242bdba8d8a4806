#include "saltbed/forces/basset.hpp"

#include <cmath>
#include <numbers>
#include <string>

#include "saltbed/error.hpp"
#include "saltbed/require.hpp"

namespace saltbed {

namespace {

void require_positive(double value, const char* what) {
  saltbed::require_positive(value, std::string("Basset history: ") + what);
}

// Compaction of the point buffer: the folded prefix is erased once it is
// longer than this and than the live window (amortised O(1) per point).
constexpr std::size_t kCompactAfter = 64;

}  // namespace

BassetHistory::BassetHistory(double diameter, double fluid_density, double kinematic_viscosity,
                             BassetOptions options)
    : options_(options) {
  require_positive(diameter, "diameter D (m)");
  require_positive(fluid_density, "fluid density (kg/m^3)");
  require_positive(kinematic_viscosity, "kinematic viscosity (m^2/s)");
  require_positive(options_.window, "window T_w (s)");
  require_positive(options_.impact_duration, "impact duration (s)");
  const double mu = fluid_density * kinematic_viscosity;
  prefactor_ = 1.5 * diameter * diameter * std::sqrt(std::numbers::pi * fluid_density * mu);
  const double tw = options_.window;
  const double h = kTailStep;
  const double norm = 1.0 / std::sqrt(std::numbers::pi * tw);
  for (int k = 0; k < kTailModes; ++k) {
    const double y = kTailTopNode - static_cast<double>(kTailModes - 1 - k) * h;
    lambda_[k] = std::exp(y) / tw;
    weight_[k] = h * std::exp(0.5 * y) * norm;
  }
  // Slowest mode: half a trapezoid cell plus the remainder 2 e^{y_0/2}.
  const double y0 = kTailTopNode - static_cast<double>(kTailModes - 1) * h;
  weight_[0] = (0.5 * h + 2.0) * std::exp(0.5 * y0) * norm;
  reset(0.0, Eigen::Vector2d::Zero());
}

void BassetHistory::reset(double t, const Eigen::Vector2d& relative_velocity) {
  if (!std::isfinite(t) || !relative_velocity.allFinite()) {
    throw InputError("Basset history: reset needs a finite time and relative velocity");
  }
  points_.clear();
  first_ = 0;
  points_.push_back({t, relative_velocity});
  t_ref_ = t;
  for (auto& m : mode_) m.setZero();
  tail_empty_ = true;
}

void BassetHistory::push(double t, const Eigen::Vector2d& u) {
  if (first_ > kCompactAfter && 2 * first_ > points_.size()) {
    points_.erase(points_.begin(), points_.begin() + static_cast<std::ptrdiff_t>(first_));
    first_ = 0;
  }
  points_.push_back({t, u});
}

void BassetHistory::commit(double t, const Eigen::Vector2d& relative_velocity) {
  const Point& last = points_.back();
  if (!(t >= last.t) || !std::isfinite(t)) {
    throw InputError("Basset history: commit at t = " + std::to_string(t) +
                     " s before the last stored time " + std::to_string(last.t) + " s");
  }
  if (t == last.t) {
    points_.back().u = relative_velocity;  // same instant: the newer value stands
  } else {
    push(t, relative_velocity);
  }
  fold_old(t);
}

void BassetHistory::jump(double t, const Eigen::Vector2d& relative_velocity_after) {
  if (points_.back().t != t) {
    throw InputError("Basset history: an impact at t = " + std::to_string(t) +
                     " s needs the pre-impact state committed at that time first (last stored " +
                     std::to_string(points_.back().t) + " s)");
  }
  if (!relative_velocity_after.allFinite()) {
    throw InputError("Basset history: the post-impact relative velocity must be finite");
  }
  push(t, relative_velocity_after);
}

void BassetHistory::fold_old(double t_now) {
  const double cutoff = t_now - options_.window;
  if (points_.size() - first_ < 2 || points_[first_ + 1].t > cutoff) return;
  // Move the modes' reference time to t_now once, then add every segment
  // whose newest point is older than the window.
  if (!tail_empty_) {
    for (int k = 0; k < kTailModes; ++k) mode_[k] *= std::exp(-lambda_[k] * (t_now - t_ref_));
  }
  t_ref_ = t_now;
  while (points_.size() - first_ >= 2 && points_[first_ + 1].t <= cutoff) {
    const Point& a = points_[first_];
    const Point& b = points_[first_ + 1];
    // A jump (equal times) is the ramp over the impact duration before it.
    const double length = b.t > a.t ? b.t - a.t : options_.impact_duration;
    const Eigen::Vector2d delta = b.u - a.u;
    for (int k = 0; k < kTailModes; ++k) {
      // integral over the segment of (delta/length) exp(-lambda (t_ref - tau)).
      const double x = lambda_[k] * length;
      const double mean = x > 0.0 ? -std::expm1(-x) / x : 1.0;
      mode_[k] += delta * (std::exp(-lambda_[k] * (t_ref_ - b.t)) * mean);
    }
    tail_empty_ = false;
    ++first_;
  }
}

Eigen::Vector2d BassetHistory::integral(double t, const Eigen::Vector2d& relative_velocity_now) const {
  const Point& last = points_.back();
  if (!(t >= last.t)) {
    throw InputError("Basset history: force asked at t = " + std::to_string(t) +
                     " s, before the last stored time " + std::to_string(last.t) + " s");
  }
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  const std::size_t n = points_.size();
  double root_a = std::sqrt(t - points_[first_].t);
  for (std::size_t i = first_; i + 1 < n; ++i) {
    const Point& a = points_[i];
    const Point& b = points_[i + 1];
    const double root_b = std::sqrt(t - b.t);
    // Segment: 2 delta / (sqrt(t - t_a) + sqrt(t - t_b)); jump: the ramp
    // from t_j - delta, 2 delta / (sqrt(t - t_j + delta) + sqrt(t - t_j)).
    const double start = b.t > a.t ? root_a : std::sqrt(t - b.t + options_.impact_duration);
    sum += (b.u - a.u) * (2.0 / (start + root_b));
    root_a = root_b;
  }
  if (t > last.t) sum += (relative_velocity_now - last.u) * (2.0 / std::sqrt(t - last.t));
  if (!tail_empty_) {
    const double age = t - t_ref_;
    for (int k = 0; k < kTailModes; ++k) {
      sum += mode_[k] * (weight_[k] * std::exp(-lambda_[k] * age));
    }
  }
  return sum;
}

Eigen::Vector2d BassetHistory::force(double t, const Eigen::Vector2d& relative_velocity_now) const {
  return prefactor_ * integral(t, relative_velocity_now);
}

double BassetHistory::tail_kernel(double s) const {
  double sum = 0.0;
  for (int k = 0; k < kTailModes; ++k) sum += weight_[k] * std::exp(-lambda_[k] * s);
  return sum;
}

bool BassetHistory::same_state(const BassetHistory& other) const {
  if (points_.size() != other.points_.size() || first_ != other.first_ ||
      t_ref_ != other.t_ref_ || tail_empty_ != other.tail_empty_) {
    return false;
  }
  for (std::size_t i = 0; i < points_.size(); ++i) {
    if (points_[i].t != other.points_[i].t || points_[i].u != other.points_[i].u) return false;
  }
  for (int k = 0; k < kTailModes; ++k) {
    if (mode_[k] != other.mode_[k]) return false;
  }
  return true;
}

}  // namespace saltbed
