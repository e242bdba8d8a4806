#pragma once
// What a run does and where each trajectory starts.

#include <Eigen/Core>
#include <cstdint>

namespace saltbed {

// The grain's state at the start of every trajectory.
struct StartState {
  // y of the centre (m): above the bed's reach (reachable_top_height + D/2,
  // 2.59 mm for the default bed).
  double height = 3.0e-3;
  Eigen::Vector2d velocity{0.0, 0.0};  // (m/s)
  double omega = 0.0;               // rad/s, counterclockwise-positive
};

// What a run does. A scene simulates only the stages it calls for: a bed
// study builds no flow, a collision study integrates nothing.
enum class RunStage {
  Saltation,  // flights and impacts, hop after hop (needs the flow)
  Collision,  // one impact per trajectory: a straight descent from the start
              // state onto a local section, resolved by the impulse law
  Bed,        // beds only: `trajectories` beds of `hops` spheres each
};

struct RunParameters {
  RunStage stage = RunStage::Saltation;
  std::uint64_t trajectories = 100;  // >= 1 (beds, for the bed stage)
  std::uint64_t hops = 100;          // per trajectory, >= 1 (spheres per bed, >= 2, for the bed stage)
  StartState start;
};

}  // namespace saltbed
