#include "saltbed/forces/basset.hpp"

#include <array>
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

// 1/n for the series' terms, so that they multiply rather than divide.
constexpr std::array<double, kSeriesDegree + 2> kReciprocal = [] {
  std::array<double, kSeriesDegree + 2> r{};
  for (int n = 1; n < kSeriesDegree + 2; ++n) r[static_cast<std::size_t>(n)] = 1.0 / n;
  return r;
}();

}  // namespace

// exp(-x) for x >= 0: up to kSeriesLimit its Taylor polynomial of degree
// kSeriesDegree, whose truncation error is below rounding (basset.hpp).
double basset_decay(double x) {
  if (x <= kSeriesLimit) {
    double sum = 1.0;
    for (int n = kSeriesDegree; n >= 1; --n) sum = 1.0 - x * sum * kReciprocal[static_cast<std::size_t>(n)];
    return sum;
  }
  return std::exp(-x);
}

// -expm1(-x)/x for x >= 0, the mean of exp(-lambda s) over a segment of
// x = lambda L; up to kSeriesLimit the sum of (-x)^n/(n+1)! to the same
// degree (error x^(d+1)/(d+2)!).
double basset_segment_mean(double x) {
  if (x <= kSeriesLimit) {
    double sum = 1.0;
    for (int n = kSeriesDegree + 1; n >= 2; --n) sum = 1.0 - x * sum * kReciprocal[static_cast<std::size_t>(n)];
    return sum;
  }
  return -std::expm1(-x) / x;
}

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
  set_series_sums();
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
  rereference(t);
  fold_old(t);
  if (!tail_empty_) set_series_sums();
}

void BassetHistory::rereference(double t) {
  if (!tail_empty_ && t != t_ref_) {
    for (int k = 0; k < kTailModes; ++k) mode_[k] *= basset_decay(lambda_[k] * (t - t_ref_));
  }
  t_ref_ = t;
}

void BassetHistory::set_series_sums() {
  for (auto& sums : series_) sums[0].setZero();
  for (int k = 0; k < kTailModes; ++k) {
    // w_k M_k lambda_k^n / n!, n = 0 .. kSeriesDegree.
    Eigen::Vector2d term = weight_[k] * mode_[k];
    for (int n = 0; n <= kSeriesDegree; ++n) {
      if (n > 0) term *= lambda_[k] * kReciprocal[static_cast<std::size_t>(n)];
      series_[n][k + 1] = series_[n][k] + term;
    }
  }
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
  // The modes are referenced at t_now (commit): add every segment whose
  // newest point is older than the window.
  while (points_.size() - first_ >= 2 && points_[first_ + 1].t <= cutoff) {
    const Point& a = points_[first_];
    const Point& b = points_[first_ + 1];
    // A jump (equal times) is the ramp over the impact duration before it.
    const double length = b.t > a.t ? b.t - a.t : options_.impact_duration;
    const Eigen::Vector2d delta = b.u - a.u;
    for (int k = 0; k < kTailModes; ++k) {
      // integral over the segment of (delta/length) exp(-lambda (t_ref - tau)).
      mode_[k] += delta * (basset_decay(lambda_[k] * (t_ref_ - b.t)) *
                          basset_segment_mean(lambda_[k] * length));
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
  // The window's segments, summed in two scalars (kept in registers; the
  // same operations, in the same order, as a sum of 2-vectors).
  double sum_x = 0.0, sum_y = 0.0;
  const Point* p = points_.data();
  const std::size_t n = points_.size();
  double root_a = std::sqrt(t - p[first_].t);
  for (std::size_t i = first_; i + 1 < n; ++i) {
    const Point& a = p[i];
    const Point& b = p[i + 1];
    const double root_b = std::sqrt(t - b.t);
    // Segment: 2 delta / (sqrt(t - t_a) + sqrt(t - t_b)); jump: the ramp
    // from t_j - delta, 2 delta / (sqrt(t - t_j + delta) + sqrt(t - t_j)).
    const double start = b.t > a.t ? root_a : std::sqrt(t - b.t + options_.impact_duration);
    const double factor = 2.0 / (start + root_b);
    sum_x += (b.u.x() - a.u.x()) * factor;
    sum_y += (b.u.y() - a.u.y()) * factor;
    root_a = root_b;
  }
  Eigen::Vector2d sum(sum_x, sum_y);
  if (t > last.t) sum += (relative_velocity_now - last.u) * (2.0 / std::sqrt(t - last.t));
  if (!tail_empty_) {
    // The modes are referenced at the last commit, t_ref_ <= t. The slow
    // modes (lambda_k tau <= kSeriesLimit; lambda grows with k) by their
    // running sums of the series, the rest one exponential each.
    const double tau = t - t_ref_;
    int slow = 0;
    while (slow < kTailModes && lambda_[slow] * tau <= kSeriesLimit) ++slow;
    Eigen::Vector2d slow_sum = series_[kSeriesDegree][slow];
    for (int power = kSeriesDegree - 1; power >= 0; --power) slow_sum = series_[power][slow] - tau * slow_sum;
    sum += slow_sum;
    for (int k = slow; k < kTailModes; ++k) {
      sum += mode_[k] * (weight_[k] * std::exp(-lambda_[k] * tau));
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
