#include "saltbed/scene/scene_flight.hpp"

#include "saltbed/forces/shields.hpp"

namespace saltbed {

FlowProfileParameters flow_profile_parameters(const Scene& scene) {
  const FlowParameters& flow = scene.flow;
  return {
      .shear_velocity =
          resolve_shear_velocity(flow, scene.fluid, scene.particle, scene.forces.gravity),
      // 0 in the Scene means "not given": the roughness of the bed's own sand.
      .roughness_height =
          flow.roughness_height > 0.0 ? flow.roughness_height : scene.bed.mean_diameter,
      .zero_plane = flow.zero_plane,
      .von_karman = flow.von_karman,
      .kinematic_viscosity = scene.fluid.kinematic_viscosity,
      .wall_law = flow.wall_law,
  };
}

FlightParameters flight_parameters(const Scene& scene) {
  return {
      .grain = scene.particle,
      .fluid = scene.fluid,
      .forces = scene.forces,
      .effects = scene.effects,
      .bed_slope = scene.flow.bed_slope,
      .flow = flow_profile_parameters(scene),
  };
}

}  // namespace saltbed
