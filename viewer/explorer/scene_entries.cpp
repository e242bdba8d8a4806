#include "explorer/scene_entries.hpp"

#include <algorithm>

#include "saltbed/scene/scene_schema.hpp"

namespace saltbed::explorer {

std::vector<SceneEntry> scene_entries(const Scene& scene) {
  std::vector<SceneEntry> entries;
  for (const SceneKey& key : scene_keys()) {
    SceneEntry entry;
    entry.key = std::string(key.path);
    if (key.is_given(scene)) {
      entry.value = key_value_text(key, scene);
      entry.comment = key_comment(key);
    } else if (!key.stand_in.empty()) {
      entry.comment = "not given: " + std::string(key.stand_in);
      entry.given = false;
    } else {
      continue;  // the other way of giving it is listed
    }
    entries.push_back(std::move(entry));
  }
  return entries;
}

const std::vector<std::string_view>& bed_model_parameter_keys() {
  static const std::vector<std::string_view> keys = [] {
    std::vector<std::string_view> model_keys;
    for (const SceneKey& key : scene_keys()) {
      if (!key.models.empty()) model_keys.push_back(key.path);
    }
    return model_keys;
  }();
  return keys;
}

bool is_bed_model_parameter(std::string_view key) {
  const auto& keys = bed_model_parameter_keys();
  return std::find(keys.begin(), keys.end(), key) != keys.end();
}

bool applies_to_model(std::string_view path, BedModel model) {
  const SceneKey* key = find_scene_key(path);
  return key == nullptr || key->applies_to(model);
}

}  // namespace saltbed::explorer
