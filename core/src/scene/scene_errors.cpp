#include "scene_errors.hpp"

#include <algorithm>
#include <optional>

#include "edit_distance.hpp"
#include "saltbed/error.hpp"
#include "saltbed/scene/scene_schema.hpp"

namespace saltbed {

namespace {

std::string_view leaf_of(std::string_view name) {
  const std::size_t dot = name.rfind('.');
  return dot == std::string_view::npos ? name : name.substr(dot + 1);
}

std::string_view table_of(std::string_view name) {
  const std::size_t dot = name.rfind('.');
  return dot == std::string_view::npos ? std::string_view{} : name.substr(0, dot);
}

// The known key or table nearest to a misspelt one: the same last part in
// another table first ("transport_stage" -> "flow.transport_stage"), then
// the smallest edit distance within a third of the name.
std::optional<std::string> closest_name(std::string_view wrong) {
  std::vector<std::string> candidates;
  for (const SceneKey& key : scene_keys()) candidates.emplace_back(key.path);
  for (const std::string& name : scene_tables()) candidates.push_back(name);
  for (const std::string& candidate : candidates) {
    if (leaf_of(candidate) == leaf_of(wrong)) return candidate;
  }
  std::optional<std::string> best;
  std::size_t best_distance = std::max<std::size_t>(2, wrong.size() / 3) + 1;
  for (const std::string& candidate : candidates) {
    const std::size_t distance = edit_distance(wrong, candidate);
    if (distance < best_distance) {
      best_distance = distance;
      best = candidate;
    }
  }
  return best;
}

}  // namespace

bool Where::gave(std::string_view key) const {
  return given != nullptr && std::find(given->begin(), given->end(), key) != given->end();
}

void fail(const Where& where, std::string_view key, std::string_view what,
          const toml::source_region* region) {
  std::string message = where.source;
  if (where.document != nullptr) {
    std::optional<toml::source_position> position;
    if (region != nullptr && region->begin) {
      position = region->begin;
    } else if (const toml::node* node = where.document->at_path(key).node()) {
      if (node->source().begin) position = node->source().begin;
    }
    if (position) {
      message += ":" + std::to_string(position->line) + ":" + std::to_string(position->column);
    }
  }
  message += ": ";
  message += key;
  message += ": ";
  message += what;
  throw InputError(message);
}

std::string type_name(const toml::node& node) {
  switch (node.type()) {
    case toml::node_type::string: return "a string";
    case toml::node_type::integer: return "an integer";
    case toml::node_type::floating_point: return "a floating-point number";
    case toml::node_type::boolean: return "a boolean";
    case toml::node_type::array: return "an array";
    case toml::node_type::table: return "a table";
    case toml::node_type::date: return "a date";
    case toml::node_type::time: return "a time";
    case toml::node_type::date_time: return "a date-time";
    case toml::node_type::none: break;
  }
  return "nothing";
}

std::string keys_of_table(std::string_view table) {
  std::string list;
  for (const SceneKey& key : scene_keys()) {
    if (key.table() != table) continue;
    if (!list.empty()) list += ", ";
    list += key.leaf();
  }
  for (const std::string& name : scene_tables()) {
    if (table_of(name) != table) continue;
    if (!list.empty()) list += ", ";
    list += "[" + name + "]";
  }
  return list;
}

void fail_unknown(const Where& where, std::string_view key, bool is_table,
                  const toml::source_region* region) {
  // Values that look like keys but belong elsewhere.
  if (key == "collision.fluid_density") {
    fail(where, key, "not a key: the impulse law uses the scene's fluid, fluid.density", region);
  }
  if (key == "collision.added_mass_coefficient") {
    fail(where, key,
         "not a key: the impulse law uses the C_M of the flight, forces.added_mass_coefficient",
         region);
  }
  if (key == "effects.gravity" || key == "effects.buoyancy") {
    fail(where, key,
         "not a key: gravity and buoyancy always act (forces.gravity sets g in m/s^2)", region);
  }
  std::string what = is_table ? "unknown table" : "unknown key";
  if (const auto suggestion = closest_name(key)) {
    what += "; did you mean " + *suggestion + "?";
  } else {
    const std::string_view table = table_of(key);
    if (is_scene_table(table)) {
      what += "; [" + std::string(table) + "] has " + keys_of_table(table);
    } else {
      what += "; the scene has name, seed and " + keys_of_table({});
    }
  }
  fail(where, key, what, region);
}

}  // namespace saltbed
