#pragma once
// The scene as a list of editable entries for the scene panel: every key of
// the scene schema (scene_schema.hpp) that scene_to_toml writes, dotted as
// set_scene_value takes it, with its value as TOML text and the comment
// (unit and range) the writer gives it.

#include <string>
#include <string_view>
#include <vector>

#include "saltbed/bed/bed_model.hpp"
#include "saltbed/scene/scene.hpp"

namespace saltbed::explorer {

struct SceneEntry {
  std::string key;      // "collision.restitution"
  std::string value;    // "0.65"; empty when not given
  std::string comment;  // "e (dimensionless), in [0, 1]"
  // False for an optional key the scene leaves out (bed.impact_level,
  // flow.roughness_height): its comment says what stands in for it.
  bool given = true;
};

// In file order; an optional key left out is listed with what stands in
// for it, a key given the other way (flow.shear_velocity computed from the
// transport stage) not at all.
std::vector<SceneEntry> scene_entries(const Scene& scene);

// The parameters of the bed models (bed_model.hpp): the schema's keys that
// apply to some models only, in file order: bed.impact_level,
// bed.lattice_origin, bed.neighbour_spacing_ratio, bed.placement_segment_ratio,
// collision.takeoff_speed_ratio, collision.takeoff_angle.
const std::vector<std::string_view>& bed_model_parameter_keys();
bool is_bed_model_parameter(std::string_view key);

// Whether a scene key means something for `model` (the schema's models of
// the key); every key that is not a model parameter always.
bool applies_to_model(std::string_view key, BedModel model);

}  // namespace saltbed::explorer
