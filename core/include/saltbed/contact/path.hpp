#pragma once
// The path of a grain's centre between impacts, as the contact search sees
// it: position and velocity at any time of the flight, and a bound on the
// acceleration. The contact search needs nothing else, so closed-form paths
// (here) and integrated flights with dense output (the saltation engine) go
// through the same interface.

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <limits>

namespace saltbed {

// An axis-aligned box (length unit of the bed) that holds a stretch of path.
struct PathBox {
  double x_min = -std::numeric_limits<double>::infinity();
  double x_max = std::numeric_limits<double>::infinity();
  double y_min = -std::numeric_limits<double>::infinity();
  double y_max = std::numeric_limits<double>::infinity();

  // Squared distance from `point` to the box (0 inside): a lower bound on
  // the squared distance from it to every point of the stretch. Squared,
  // because the searches compare it with a squared reach (no hypot).
  double squared_distance_to(const Eigen::Vector2d& point) const {
    const double dx = std::max({x_min - point.x(), 0.0, point.x() - x_max});
    const double dy = std::max({y_min - point.y(), 0.0, point.y() - y_max});
    return dx * dx + dy * dy;
  }
};

class Path {
 public:
  virtual ~Path() = default;
  // Centre position (length unit of the bed) at time t.
  virtual Eigen::Vector2d position(double t) const = 0;
  // Velocity (length unit per time unit) at time t.
  virtual Eigen::Vector2d velocity(double t) const = 0;
  // An upper bound on |acceleration| over [t0, t1]; the contact search uses
  // it to prove that no contact hides between two samples.
  virtual double max_acceleration(double t0, double t1) const = 0;
  // A box guaranteed to hold the path over [t0, t1], so that the searches
  // can pass over what the path cannot reach without evaluating it. The
  // default holds everything: no pruning.
  virtual PathBox bounds(double /*t0*/, double /*t1*/) const { return {}; }
};

// Flight under a constant acceleration: a parabola, or a straight line when
// the acceleration is zero. x(t) = x0 + v0 t + a t^2 / 2.
class UniformlyAcceleratedPath final : public Path {
 public:
  UniformlyAcceleratedPath(const Eigen::Vector2d& start, const Eigen::Vector2d& velocity,
                           const Eigen::Vector2d& acceleration = Eigen::Vector2d::Zero())
      : start_(start), velocity_(velocity), acceleration_(acceleration) {}

  Eigen::Vector2d position(double t) const override {
    return start_ + velocity_ * t + 0.5 * acceleration_ * (t * t);
  }
  Eigen::Vector2d velocity(double t) const override { return velocity_ + acceleration_ * t; }
  double max_acceleration(double, double) const override { return acceleration_.norm(); }

 private:
  Eigen::Vector2d start_;
  Eigen::Vector2d velocity_;
  Eigen::Vector2d acceleration_;
};

}  // namespace saltbed
