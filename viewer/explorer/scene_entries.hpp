#pragma once
// The scene as a list of editable entries for the scene panel: every key
// scene_to_toml writes, dotted as set_scene_value takes it, with its value
// as TOML text and the comment (unit and range) the writer gives it.

#include <string>
#include <vector>

#include "saltbed/scene.hpp"

namespace saltbed::explorer {

struct SceneEntry {
  std::string key;      // "collision.restitution"
  std::string value;    // "0.65"
  std::string comment;  // "e (dimensionless), in [0, 1]"
};

// Reads scene_to_toml's own layout: [table] headers and one `key = value
// # comment` per line (its values hold no '#').
std::vector<SceneEntry> scene_entries(const Scene& scene);

}  // namespace saltbed::explorer
