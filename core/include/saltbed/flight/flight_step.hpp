#pragma once
// One step of the flight and its dense output.
//
// Every integrator returns the state and its rate at both ends of the step;
// position over the step is the quintic Hermite interpolant of position,
// velocity and acceleration at the ends (and velocity its derivative). The
// interpolant is a Path, so the contact search runs on it exactly as on a
// closed-form flight. With a fifth-order step (Dormand-Prince) the
// interpolant's own error is of the step's order; with lower-order steps it
// is below the step's error.

#include <Eigen/Core>

#include <utility>

#include "saltbed/contact/path.hpp"
#include "saltbed/forces/flight_model.hpp"

namespace saltbed {

struct FlightStep {
  double t0 = 0.0;
  double t1 = 0.0;
  FlightState start;
  FlightState end;
  FlightRate start_rate;
  FlightRate end_rate;
};

// The dense output of one step.
class StepPath final : public Path {
 public:
  explicit StepPath(const FlightStep& step);

  Eigen::Vector2d position(double t) const override;
  Eigen::Vector2d velocity(double t) const override;
  // Exact bound of the interpolant's |acceleration| over [t0, t1] within
  // the step (maximum of each component's cubic, combined).
  double max_acceleration(double t0, double t1) const override;

  // Spin, linear between the step's ends (it changes only with the
  // rotation effect, smoothly).
  double omega(double t) const;
  // Bounds of the centre's x over [t0, t1] within the step, guaranteed to
  // contain the path and within a few percent of the step's travel of the
  // true range: the section must hold every sphere near it.
  std::pair<double, double> x_range(double t0, double t1) const;
  // The highest centre elevation over the step and when it is reached.
  double highest_y(double* when = nullptr) const;

  const FlightStep& step() const { return step_; }

 private:
  FlightStep step_;
  double h_;
  // Position = sum c_k s^k, s = (t - t0) / h in [0, 1], k = 0..5, per axis.
  Eigen::Matrix<double, 2, 6> coefficients_;
};

}  // namespace saltbed
