#pragma once
// The path of a grain's centre between impacts, as the contact search sees
// it: position and velocity at any time of the flight, and a bound on the
// acceleration. The contact search needs nothing else, so closed-form paths
// (here) and integrated flights with dense output (the saltation engine) go
// through the same interface.

#include <Eigen/Core>

namespace saltbed {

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
