#pragma once
// A scene's flight-side parameters: the one place where the flow and flight
// keys of a Scene become the structs the flow profile and the flight model
// take (as SaltationSetup turns the bed keys into SectionParameters). Below
// this, nothing reads a Scene; a study that is not a scene writes the
// structs itself.

#include "saltbed/forces/flight_model.hpp"
#include "saltbed/forces/flow_profile.hpp"
#include "saltbed/scene/scene.hpp"

namespace saltbed {

// The scene's mean flow, resolved: u* by resolve_shear_velocity() (given, or
// from the transport stage), k_s = flow.roughness_height or bed.mean_diameter
// when it is 0, y_0, kappa, the fluid's nu and the wall law. Throws
// InputError when the scene gives no usable u*.
FlowProfileParameters flow_profile_parameters(const Scene& scene);

// The scene's grain, fluid, forces, effects, bed slope and flow
// (flow_profile_parameters()). Throws as flow_profile_parameters() does;
// the rest is checked by FlightModel.
FlightParameters flight_parameters(const Scene& scene);

}  // namespace saltbed
