#pragma once
// A scene: everything that fixes a saltation run, written once in
// assets/scenes/*.toml and used by the command line, tests, figures, the
// viewer and the benchmarks. Fixed configuration only (as MuJoCo's mjModel):
// the changing state of a run lives elsewhere.
//
// Units are SI throughout (m, s, kg). The frame is the paper's: x
// downstream along the mean bed, y up from the mean level of bed centroids.
// Defaults are those of assets/scenes/default.toml: 0.5 mm quartz sand in
// water over a bed of the same sand.

#include <cstdint>
#include <string>

#include "saltbed/bed/bed_model.hpp"
#include "saltbed/bed/bed_parameters.hpp"
#include "saltbed/flight/numerics_parameters.hpp"
#include "saltbed/forces/flow_parameters.hpp"
#include "saltbed/forces/force_parameters.hpp"
#include "saltbed/impulse/impulse_law.hpp"
#include "saltbed/section/section.hpp"
#include "saltbed/trajectory/run_parameters.hpp"

namespace saltbed {

struct Scene {
  std::string name = "default";
  std::uint64_t seed = 1;
  FluidParameters fluid;
  FlowParameters flow;
  ParticleParameters particle;
  // mean_diameter in m, sigma_r, elevations (eq. 1): the sand of the grain.
  BedParameters bed{.mean_diameter = 0.5e-3, .sigma_r = 0.3};
  SectionStart section_start = SectionStart::Stationary;
  // The bed and collision model: the paper's, or one it reviews (bed_model.hpp).
  BedModelParameters bed_model;
  CollisionParameters collision;    // restitution, frictions, gamma of the impact
  Effects effects;
  ForceParameters forces;
  NumericsParameters numerics;
  RunParameters run;
};

}  // namespace saltbed
