#pragma once
// How a flight is integrated and how its contact is found
// (flight_integrator.hpp, trajectory_stepper.hpp).

#include <cstdint>

namespace saltbed {

enum class IntegratorKind {
  ExplicitEuler,      // the paper's "iterative scheme", first order
  RungeKutta4,        // classical fourth order, fixed step
  DormandPrince,      // adaptive 5(4) with dense output (default)
  ExponentialEuler,   // drag integrated exactly over the step: stable for dt >> tau_p
};

enum class ContactDetection {
  Located,    // root of the gap on each step's dense output (default)
  EndOfStep,  // the paper's test of eq. 3 at the end of every step
};

struct NumericsParameters {
  IntegratorKind integrator = IntegratorKind::DormandPrince;
  // Fixed step (s) of ExplicitEuler, RungeKutta4 and ExponentialEuler, > 0.
  double step = 1.0e-4;
  // Dormand-Prince: relative and absolute error tolerance per step
  // (dimensionless, on the state scaled by D and u*), in (0, 0.1).
  double tolerance = 1.0e-5;
  ContactDetection contact = ContactDetection::Located;
  // Bounds (each reached bound ends the hop with a stated outcome):
  double max_hop_duration = 10.0;          // s: a longer flight is "suspended"
  std::uint64_t max_steps_per_hop = 1000000;
};

}  // namespace saltbed
