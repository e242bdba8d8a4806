#pragma once
// The scene schema: one row per scene-file key, with its TOML path, type,
// unit, default, range, the bed models it applies to and its doc. Reading
// and writing scene files (scene_file.hpp), set_scene_value, the suggestions
// for misspelt keys, the range checks, the explorer's Scene panel and the key
// tables of docs/scenes.md are all generated from it, so they cannot
// disagree. Rules that tie keys together (a grain denser than the fluid,
// f_k <= f_s, a start above the bed's reach, ...) are named functions in
// scene_rules.hpp, beside it.

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "saltbed/bed/bed_model.hpp"
#include "saltbed/require.hpp"
#include "saltbed/scene/scene.hpp"

namespace saltbed {

enum class KeyType {
  Real,          // a TOML float (an integer is read as one)
  OptionalReal,  // a float that a scene may leave out (std::optional)
  Count,         // a TOML integer >= 0 (std::uint64_t)
  Boolean,
  Text,
  Choice,        // a string out of a descriptor table (descriptors.hpp)
  Vector2,       // [x, y], two floats
};

// TOML integers are signed 64-bit: a count above this could not be written
// back to a scene file.
inline constexpr std::uint64_t kMaxTomlInteger = 9223372036854775807ull;

struct SceneKey {
  std::string_view path = {};  // dotted, as in the file: "flow.transport_stage"
  KeyType type = KeyType::Real;

  // The writer's comment is composed of these, in this order:
  //   quantity (unit), range note      e.g. "rho (kg/m^3), > 0"
  // for choices `quantity: a, b or c`, for booleans and text the quantity.
  std::string_view quantity = {};
  std::string_view unit = {};  // "kg/m^3", "dimensionless", "count"; empty for none
  // Reals (each component of a vector): the values validate_scene accepts.
  Range range = kAnyFinite;
  // Counts: the smallest allowed (the largest is kMaxTomlInteger).
  std::uint64_t minimum = 0;
  // A range that a cross-key rule checks, shown in place of `range`
  // ("> fluid.density", ">= f_k").
  std::string_view range_rule = {};
  std::string_view note = {};  // the comment's tail, after the range
  std::string_view doc = {};   // docs/scenes.md's meaning: one line
  // docs/scenes.md's default: TOML text of the Scene's default, or a phrase
  // ("required", "none", "not given: ...") for keys without one.
  std::string_view default_text = {};

  // The bed models the key means something for; empty: every model.
  std::vector<BedModel> models = {};

  // Whether the scene gives the key (null: always); a key not given is
  // written as a comment: "# leaf: not given, <stand_in>", or "# leaf:
  // computed from <derived_from>", or not at all when both are empty.
  bool (*given)(const Scene&) = nullptr;
  // Whether validate_scene checks `range` (null: when given). A key whose
  // range a rule checks in context (flow.shear_velocity) says when.
  bool (*checked)(const Scene&) = nullptr;
  std::string_view stand_in = {};
  std::string_view derived_from = {};

  // The accessor of the Scene member; only the one of `type` is set.
  double& (*real)(Scene&) = nullptr;
  std::optional<double>& (*optional_real)(Scene&) = nullptr;
  std::uint64_t& (*count)(Scene&) = nullptr;
  bool Effects::*effect = nullptr;  // booleans are the effects' switches
  std::string& (*text)(Scene&) = nullptr;
  Eigen::Vector2d& (*vector)(Scene&) = nullptr;
  // Choices: the names in order, the current one (empty when the value has
  // no name), and the setter (false for a name outside the list).
  std::vector<std::string_view> choices = {};
  std::string_view (*choice_name)(const Scene&) = nullptr;
  bool (*set_choice)(Scene&, std::string_view) = nullptr;

  std::string_view table() const;  // "flow"; empty at the top level
  std::string_view leaf() const;   // "transport_stage"
  bool is_given(const Scene& scene) const { return given == nullptr || given(scene); }
  bool is_checked(const Scene& scene) const {
    return checked != nullptr ? checked(scene) : is_given(scene);
  }
  bool applies_to(BedModel model) const;
};

// Every key, in file order (the writer emits them in this order).
std::span<const SceneKey> scene_keys();

// The key at `path`, or null.
const SceneKey* find_scene_key(std::string_view path);

// The range of the key at `path`, for the engine's own checks of structs
// that hold scene keys (ImpactParameters, BedParameters), so that a range is
// written once. Throws std::logic_error for a path the schema lacks.
const Range& scene_key_range(std::string_view path);

// Every table: each prefix of a key ("run" and "run.start").
const std::vector<std::string>& scene_tables();
bool is_scene_table(std::string_view name);

// The writer's comment of a key: "rho (kg/m^3), > 0".
std::string key_comment(const SceneKey& key);

// The key's value in `scene` as TOML text ("0.65", "\"rk4\"", "[0.05, 0.0]"),
// exactly as scene_to_toml writes it; "" for a choice with no name, empty
// for an optional key the scene leaves out.
std::string key_value_text(const SceneKey& key, const Scene& scene);

// "\"a\", \"b\" or \"c\"" (quoted) or "a, b or c" (bare): a choice's names.
std::string choice_list(const std::vector<std::string_view>& names, bool quoted);

}  // namespace saltbed
