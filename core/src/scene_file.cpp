// Scene files (scene_file.hpp). One list of keys drives reading, writing,
// set_scene_value and the suggestions for misspelt keys, so that they cannot
// disagree about what a scene file holds.

#include "saltbed/scene_file.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <limits>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "saltbed/error.hpp"
#include "saltbed/impulse_law.hpp"

namespace saltbed {
namespace {

// TOML integers are signed 64-bit: a count above this could not be written
// back to a scene file.
constexpr std::uint64_t kMaxTomlInteger =
    static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max());

// Largest bed slope: steeper channels are outside the model's scope.
constexpr double kMaxBedSlope = std::numbers::pi / 4.0;  // rad

// Upper bound of the Dormand-Prince tolerance: above 10 % the error control
// no longer controls anything.
constexpr double kMaxTolerance = 0.1;

// Shortest text that reads back to the same double.
std::string show(double value) {
  std::array<char, 64> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  std::string text(buffer.data(), result.ptr);
  // "5e-04" -> "5e-4", "1e+300" -> "1e300": the same number, as people write it.
  const std::size_t e = text.find('e');
  if (e != std::string::npos) {
    std::size_t digits = e + 1;
    if (text[digits] == '+') {
      text.erase(digits, 1);
    } else if (text[digits] == '-') {
      ++digits;
    }
    while (digits + 1 < text.size() && text[digits] == '0') text.erase(digits, 1);
  }
  return text;
}

// Six significant digits, for derived values in messages.
std::string show_short(double value) {
  std::array<char, 64> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value,
                                    std::chars_format::general, 6);
  return std::string(buffer.data(), result.ptr);
}

// A TOML float: the shortest round-trip form, with ".0" when it would
// otherwise read as an integer ("1000" -> "1000.0"); inf and nan are TOML.
std::string toml_real(double value) {
  std::string text = show(value);
  if (std::isfinite(value) && text.find_first_of(".e") == std::string::npos) text += ".0";
  return text;
}

std::string toml_string(std::string_view text) {
  std::string out = "\"";
  for (const char c : text) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      case '\r': out += "\\r"; break;
      case '\b': out += "\\b"; break;
      case '\f': out += "\\f"; break;
      default: {
        const auto byte = static_cast<unsigned char>(c);
        if (byte < 0x20 || byte == 0x7f) {
          std::array<char, 8> escape{};
          std::snprintf(escape.data(), escape.size(), "\\u%04X", static_cast<unsigned>(byte));
          out += escape.data();
        } else {
          out += c;
        }
      }
    }
  }
  out += '"';
  return out;
}

// TOML text must be UTF-8; a name that is not could be written but not read.
bool is_valid_utf8(std::string_view text) {
  std::size_t i = 0;
  while (i < text.size()) {
    const auto lead = static_cast<unsigned char>(text[i]);
    std::size_t length = 0;
    std::uint32_t code = 0;
    if (lead < 0x80) {
      ++i;
      continue;
    } else if ((lead & 0xE0) == 0xC0) {
      length = 2;
      code = lead & 0x1Fu;
    } else if ((lead & 0xF0) == 0xE0) {
      length = 3;
      code = lead & 0x0Fu;
    } else if ((lead & 0xF8) == 0xF0) {
      length = 4;
      code = lead & 0x07u;
    } else {
      return false;
    }
    if (i + length > text.size()) return false;
    for (std::size_t k = 1; k < length; ++k) {
      const auto next = static_cast<unsigned char>(text[i + k]);
      if ((next & 0xC0) != 0x80) return false;
      code = (code << 6) | (next & 0x3Fu);
    }
    // Overlong forms, surrogates and code points past U+10FFFF.
    static constexpr std::array<std::uint32_t, 5> kMinimum{0, 0, 0x80, 0x800, 0x10000};
    if (code < kMinimum[length] || code > 0x10FFFF || (code >= 0xD800 && code <= 0xDFFF)) {
      return false;
    }
    i += length;
  }
  return true;
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

// ---------------------------------------------------------------------------
// Names of the enumerations, as written in scene files.

template <class E>
struct Named {
  std::string_view name;
  E value;
};

constexpr std::array<Named<ShieldsCurve>, 3> kShieldsCurves{{
    {"van_rijn", ShieldsCurve::VanRijn},
    {"soulsby_whitehouse", ShieldsCurve::SoulsbyWhitehouse},
    {"brownlie", ShieldsCurve::Brownlie},
}};
constexpr std::array<Named<WallLaw>, 4> kWallLaws{{
    {"automatic", WallLaw::Automatic},
    {"smooth", WallLaw::Smooth},
    {"transitional", WallLaw::Transitional},
    {"rough", WallLaw::Rough},
}};
constexpr std::array<Named<DragLaw>, 3> kDragLaws{{
    {"yen", DragLaw::Yen},
    {"schiller_naumann", DragLaw::SchillerNaumann},
    {"clift_gauvin", DragLaw::CliftGauvin},
}};
constexpr std::array<Named<IntegratorKind>, 4> kIntegrators{{
    {"explicit_euler", IntegratorKind::ExplicitEuler},
    {"rk4", IntegratorKind::RungeKutta4},
    {"dormand_prince", IntegratorKind::DormandPrince},
    {"exponential_euler", IntegratorKind::ExponentialEuler},
}};
constexpr std::array<Named<RunStage>, 3> kRunStages{{
    {"saltation", RunStage::Saltation},
    {"collision", RunStage::Collision},
    {"bed", RunStage::Bed},
}};
constexpr std::array<Named<ContactDetection>, 2> kContacts{{
    {"located", ContactDetection::Located},
    {"end_of_step", ContactDetection::EndOfStep},
}};

// Empty for a value outside the list (a Scene built with a cast).
template <class E, std::size_t N>
std::string_view name_of(const std::array<Named<E>, N>& names, E value) {
  for (const auto& named : names) {
    if (named.value == value) return named.name;
  }
  return {};
}

template <class E, std::size_t N>
E value_of(const std::array<Named<E>, N>& names, std::string_view name) {
  for (const auto& named : names) {
    if (named.name == name) return named.value;
  }
  std::string accepted;
  for (std::size_t i = 0; i < N; ++i) {
    if (i > 0) accepted += i + 1 == N ? " or " : ", ";
    accepted += toml_string(names[i].name);
  }
  throw InputError("must be " + accepted + ", got " + toml_string(name));
}

// ---------------------------------------------------------------------------
// The keys.

enum class Kind { Real, OptionalReal, Count, Boolean, Text, Choice, Vector2 };

struct KeySpec {
  std::string_view key;      // dotted, as in the file
  Kind kind = Kind::Real;
  std::string_view comment;  // meaning and unit, written after the value
  // The accessor of the Scene member; only the one of `kind` is set.
  double& (*real)(Scene&) = nullptr;
  std::optional<double>& (*optional_real)(Scene&) = nullptr;
  std::uint64_t& (*count)(Scene&) = nullptr;
  bool& (*boolean)(Scene&) = nullptr;
  std::string& (*text)(Scene&) = nullptr;
  std::string_view (*choice_name)(const Scene&) = nullptr;  // empty when invalid
  void (*set_choice)(Scene&, std::string_view) = nullptr;   // throws InputError
  Eigen::Vector2d& (*vector)(Scene&) = nullptr;
};

KeySpec spec_of(std::string_view key, Kind kind, std::string_view comment) {
  KeySpec spec;
  spec.key = key;
  spec.kind = kind;
  spec.comment = comment;
  return spec;
}
KeySpec real_key(std::string_view key, std::string_view comment, double& (*get)(Scene&)) {
  KeySpec spec = spec_of(key, Kind::Real, comment);
  spec.real = get;
  return spec;
}
KeySpec optional_real_key(std::string_view key, std::string_view comment,
                          std::optional<double>& (*get)(Scene&)) {
  KeySpec spec = spec_of(key, Kind::OptionalReal, comment);
  spec.optional_real = get;
  return spec;
}
KeySpec count_key(std::string_view key, std::string_view comment,
                  std::uint64_t& (*get)(Scene&)) {
  KeySpec spec = spec_of(key, Kind::Count, comment);
  spec.count = get;
  return spec;
}
KeySpec boolean_key(std::string_view key, std::string_view comment, bool& (*get)(Scene&)) {
  KeySpec spec = spec_of(key, Kind::Boolean, comment);
  spec.boolean = get;
  return spec;
}
KeySpec text_key(std::string_view key, std::string_view comment, std::string& (*get)(Scene&)) {
  KeySpec spec = spec_of(key, Kind::Text, comment);
  spec.text = get;
  return spec;
}
KeySpec choice_key(std::string_view key, std::string_view comment,
                   std::string_view (*name)(const Scene&),
                   void (*set)(Scene&, std::string_view)) {
  KeySpec spec = spec_of(key, Kind::Choice, comment);
  spec.choice_name = name;
  spec.set_choice = set;
  return spec;
}
KeySpec vector_key(std::string_view key, std::string_view comment,
                   Eigen::Vector2d& (*get)(Scene&)) {
  KeySpec spec = spec_of(key, Kind::Vector2, comment);
  spec.vector = get;
  return spec;
}

// The accessor of one Scene member, as a function pointer.
#define SALTBED_MEMBER(type, member) [](Scene& s) -> type& { return s.member; }
// The name getter and the setter of an enumerated member.
#define SALTBED_CHOICE(names, member)                                       \
  [](const Scene& s) { return name_of(names, s.member); },                  \
      [](Scene& s, std::string_view n) { s.member = value_of(names, n); }

// In file order: the writer emits them in this order, one [table] each.
const std::vector<KeySpec>& key_specs() {
  static const std::vector<KeySpec> specs{
      text_key("name", "the scene's name", SALTBED_MEMBER(std::string, name)),
      count_key("seed", "random seed (integer >= 0) of every bed, section and start",
                SALTBED_MEMBER(std::uint64_t, seed)),

      real_key("fluid.density", "rho (kg/m^3), > 0", SALTBED_MEMBER(double, fluid.density)),
      real_key("fluid.kinematic_viscosity", "nu (m^2/s), > 0",
               SALTBED_MEMBER(double, fluid.kinematic_viscosity)),

      real_key("flow.shear_velocity", "u* (m/s), > 0; or give transport_stage instead",
               SALTBED_MEMBER(double, flow.shear_velocity)),
      optional_real_key(
          "flow.transport_stage",
          "T = (u*^2 - u*c^2) / u*c^2 (dimensionless), >= 0; or give shear_velocity instead",
          SALTBED_MEMBER(std::optional<double>, flow.transport_stage)),
      choice_key("flow.shields_curve",
                 "critical Shields curve for T: van_rijn, soulsby_whitehouse or brownlie",
                 SALTBED_CHOICE(kShieldsCurves, flow.shields_curve)),
      choice_key("flow.wall_law", "law of the wall: automatic, smooth, transitional or rough",
                 SALTBED_CHOICE(kWallLaws, flow.wall_law)),
      real_key("flow.roughness_height", "k_s (m), > 0; bed.mean_diameter when not given",
               SALTBED_MEMBER(double, flow.roughness_height)),
      real_key("flow.zero_plane", "y_0 (m): elevation of the log law's zero, paper frame",
               SALTBED_MEMBER(double, flow.zero_plane)),
      real_key("flow.von_karman", "kappa (dimensionless), in (0, 1)",
               SALTBED_MEMBER(double, flow.von_karman)),
      real_key("flow.bed_slope", "channel slope theta (rad), in [0, pi/4)",
               SALTBED_MEMBER(double, flow.bed_slope)),

      real_key("particle.diameter", "D (m), > 0", SALTBED_MEMBER(double, particle.diameter)),
      real_key("particle.density", "rho_s (kg/m^3), > fluid.density",
               SALTBED_MEMBER(double, particle.density)),

      real_key("bed.mean_diameter", "d_mean (m), > 0", SALTBED_MEMBER(double, bed.mean_diameter)),
      real_key("bed.sigma_r", "sd of bed radii / mean radius (dimensionless), in [0, 0.3]",
               SALTBED_MEMBER(double, bed.sigma_r)),
      real_key("bed.elevation_sd_ratio",
               "sigma_y / d_mean (dimensionless), >= 0; 1/3 is the paper's eq. 1",
               SALTBED_MEMBER(double, bed.elevation_sd_ratio)),
      choice_key(
          "bed.section_start", "start of each local bed section: stationary or paper",
          [](const Scene& s) { return section_start_name(s.section_start); },
          [](Scene& s, std::string_view n) { s.section_start = parse_section_start(n); }),
      choice_key(
          "bed.model",
          "bed and collision model: kharlamov (the paper), sekine_kikkawa, nino_garcia, "
          "loukertchenko or lee_hsu (docs/models.md)",
          [](const Scene& s) { return bed_model_name(s.bed_model.model); },
          [](Scene& s, std::string_view n) { s.bed_model.model = parse_bed_model(n); }),
      optional_real_key("bed.impact_level",
                        "level models: elevation (m) of the bed surface the grain's lowest "
                        "point reaches at an impact; bed.mean_diameter / 2 when not given",
                        SALTBED_MEMBER(std::optional<double>, bed_model.impact_level)),
      optional_real_key("bed.lattice_origin",
                        "sekine_kikkawa: lattice origin x_0 (m), in [0, bed.mean_diameter), the "
                        "same in every trajectory; uniform per trajectory when not given",
                        SALTBED_MEMBER(std::optional<double>, bed_model.lattice_origin)),
      real_key("bed.neighbour_spacing_ratio",
               "nino_garcia: distance to the shielding upstream neighbour / d_mean "
               "(dimensionless), > 0",
               SALTBED_MEMBER(double, bed_model.neighbour_spacing_ratio)),
      real_key("bed.placement_segment_ratio",
               "loukertchenko: length of the bed particle's placement segment / d_mean "
               "(dimensionless), > 0",
               SALTBED_MEMBER(double, bed_model.placement_segment_ratio)),

      real_key("collision.restitution", "e (dimensionless), in [0, 1]",
               SALTBED_MEMBER(double, collision.restitution)),
      real_key("collision.kinetic_friction", "f_k (dimensionless), >= 0",
               SALTBED_MEMBER(double, collision.kinetic_friction)),
      real_key("collision.static_friction", "f_s (dimensionless), >= f_k",
               SALTBED_MEMBER(double, collision.static_friction)),
      real_key("collision.gamma",
               "share of the added mass taking part in the impact (dimensionless), >= 0",
               SALTBED_MEMBER(double, collision.gamma)),
      real_key("collision.takeoff_speed_ratio",
               "lee_hsu: take-off speed / u* (dimensionless), > 0",
               SALTBED_MEMBER(double, bed_model.takeoff_speed_ratio)),
      real_key("collision.takeoff_angle", "lee_hsu: take-off angle (rad), in (0, pi/2)",
               SALTBED_MEMBER(double, bed_model.takeoff_angle)),

      boolean_key("effects.drag", "drag force", SALTBED_MEMBER(bool, effects.drag)),
      boolean_key("effects.lift", "shear lift force", SALTBED_MEMBER(bool, effects.lift)),
      boolean_key("effects.added_mass", "added-mass force",
                  SALTBED_MEMBER(bool, effects.added_mass)),
      boolean_key("effects.magnus", "Magnus lift of the spin",
                  SALTBED_MEMBER(bool, effects.magnus)),
      boolean_key("effects.rotation", "rotational drag torque on the spin",
                  SALTBED_MEMBER(bool, effects.rotation)),
      boolean_key("effects.basset", "Basset history force, flight and impact parts",
                  SALTBED_MEMBER(bool, effects.basset)),

      choice_key("forces.drag_law", "C_D(Re): yen, schiller_naumann or clift_gauvin",
                 SALTBED_CHOICE(kDragLaws, forces.drag_law)),
      real_key("forces.lift_coefficient", "C_L (dimensionless), >= 0",
               SALTBED_MEMBER(double, forces.lift_coefficient)),
      real_key("forces.added_mass_coefficient",
               "C_M (dimensionless), >= 0; in flight and in the impact",
               SALTBED_MEMBER(double, forces.added_mass_coefficient)),
      real_key("forces.gravity", "g (m/s^2), > 0", SALTBED_MEMBER(double, forces.gravity)),

      choice_key("numerics.integrator", "explicit_euler, rk4, dormand_prince or exponential_euler",
                 SALTBED_CHOICE(kIntegrators, numerics.integrator)),
      real_key("numerics.step", "fixed step (s), > 0, of all but dormand_prince",
               SALTBED_MEMBER(double, numerics.step)),
      real_key("numerics.tolerance", "dormand_prince error per step (dimensionless), in (0, 0.1)",
               SALTBED_MEMBER(double, numerics.tolerance)),
      choice_key("numerics.contact", "contact detection: located or end_of_step",
                 SALTBED_CHOICE(kContacts, numerics.contact)),
      real_key("numerics.max_hop_duration", "(s), > 0: a longer flight ends as suspended",
               SALTBED_MEMBER(double, numerics.max_hop_duration)),
      count_key("numerics.max_steps_per_hop", "integrator steps per hop (count), >= 1",
                SALTBED_MEMBER(std::uint64_t, numerics.max_steps_per_hop)),

      choice_key("run.stage", "what the run does: saltation, collision or bed",
                 SALTBED_CHOICE(kRunStages, run.stage)),
      count_key("run.trajectories", "independent trajectories (count), >= 1",
                SALTBED_MEMBER(std::uint64_t, run.trajectories)),
      count_key("run.hops", "hops per trajectory (count), >= 1",
                SALTBED_MEMBER(std::uint64_t, run.hops)),

      real_key("run.start.height", "y of the grain centre (m), above the bed's reach",
               SALTBED_MEMBER(double, run.start.height)),
      vector_key("run.start.velocity", "[vx, vy] (m/s)",
                 SALTBED_MEMBER(Eigen::Vector2d, run.start.velocity)),
      real_key("run.start.omega", "spin (rad/s), counterclockwise-positive",
               SALTBED_MEMBER(double, run.start.omega)),
  };
  return specs;
}

#undef SALTBED_CHOICE
#undef SALTBED_MEMBER

std::string_view table_of(std::string_view key) {
  const std::size_t dot = key.rfind('.');
  return dot == std::string_view::npos ? std::string_view{} : key.substr(0, dot);
}

std::string_view leaf_of(std::string_view key) {
  const std::size_t dot = key.rfind('.');
  return dot == std::string_view::npos ? key : key.substr(dot + 1);
}

const KeySpec* find_spec(std::string_view key) {
  for (const KeySpec& spec : key_specs()) {
    if (spec.key == key) return &spec;
  }
  return nullptr;
}

// The tables: every prefix of a key ("run" and "run.start" for run.start.height).
const std::vector<std::string>& table_names() {
  static const std::vector<std::string> tables = [] {
    std::vector<std::string> names;
    for (const KeySpec& spec : key_specs()) {
      for (std::string_view table = table_of(spec.key); !table.empty(); table = table_of(table)) {
        if (std::find(names.begin(), names.end(), table) == names.end()) {
          names.emplace_back(table);
        }
      }
    }
    return names;
  }();
  return tables;
}

bool is_table_name(std::string_view name) {
  const auto& tables = table_names();
  return std::find(tables.begin(), tables.end(), name) != tables.end();
}

// ---------------------------------------------------------------------------
// Errors.

// Where a value came from, for messages.
struct Where {
  const std::string& source;
  // The parsed file, to find the line of a key; null for set_scene_value
  // and validate_scene, which have no lines.
  const toml::table* document = nullptr;
  // Keys the text gave explicitly (for "given" checks such as
  // roughness_height > 0).
  const std::vector<std::string>* given = nullptr;

  bool gave(std::string_view key) const {
    return given != nullptr && std::find(given->begin(), given->end(), key) != given->end();
  }
};

// "<source>[:line:column]: <key>: <what>". The position is that of
// `region` when given, otherwise that of the key in the document.
[[noreturn]] void fail(const Where& where, std::string_view key, std::string_view what,
                       const toml::source_region* region = nullptr) {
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

// Known keys of a table, for the message about an unknown one.
std::string keys_of_table(std::string_view table) {
  std::string list;
  for (const KeySpec& spec : key_specs()) {
    if (table_of(spec.key) != table) continue;
    if (!list.empty()) list += ", ";
    list += leaf_of(spec.key);
  }
  for (const std::string& name : table_names()) {
    if (table_of(name) != table) continue;
    if (!list.empty()) list += ", ";
    list += "[" + name + "]";
  }
  return list;
}

// The known key or table nearest to a misspelt one: the same last part in
// another table first ("transport_stage" -> "flow.transport_stage"), then
// the smallest edit distance within a third of the name.
std::optional<std::string> closest_name(std::string_view wrong) {
  std::vector<std::string> candidates;
  for (const KeySpec& spec : key_specs()) candidates.emplace_back(spec.key);
  for (const std::string& name : table_names()) candidates.push_back(name);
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

[[noreturn]] void fail_unknown(const Where& where, std::string_view key, bool is_table,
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
    if (is_table_name(table)) {
      what += "; [" + std::string(table) + "] has " + keys_of_table(table);
    } else {
      what += "; the scene has name, seed and " + keys_of_table({});
    }
  }
  fail(where, key, what, region);
}

// ---------------------------------------------------------------------------
// Reading values.

// A region only where it means something: set_scene_value parses
// "value = ..." and its line 1 would only confuse.
const toml::source_region* region_of(const Where& where, const toml::node& node) {
  return where.document != nullptr ? &node.source() : nullptr;
}

double read_real(const Where& where, std::string_view key, const toml::node& node) {
  if (const auto* real = node.as_floating_point()) return real->get();
  // Integers are numbers too: "density = 1000" means 1000.0 kg/m^3.
  if (const auto* integer = node.as_integer()) return static_cast<double>(integer->get());
  fail(where, key, "expected a number, got " + type_name(node), region_of(where, node));
}

void read_value(const KeySpec& spec, const toml::node& node, Scene& scene, const Where& where) {
  const std::string_view key = spec.key;
  const toml::source_region* region = region_of(where, node);
  switch (spec.kind) {
    case Kind::Real:
      spec.real(scene) = read_real(where, key, node);
      return;
    case Kind::OptionalReal:
      spec.optional_real(scene) = read_real(where, key, node);
      return;
    case Kind::Count: {
      const auto* integer = node.as_integer();
      if (integer == nullptr) {
        fail(where, key, "expected an integer, got " + type_name(node), region);
      }
      if (integer->get() < 0) {
        fail(where, key, "must be an integer >= 0, got " + std::to_string(integer->get()), region);
      }
      spec.count(scene) = static_cast<std::uint64_t>(integer->get());
      return;
    }
    case Kind::Boolean: {
      const auto* boolean = node.as_boolean();
      if (boolean == nullptr) {
        fail(where, key, "expected true or false, got " + type_name(node), region);
      }
      spec.boolean(scene) = boolean->get();
      return;
    }
    case Kind::Text: {
      const auto* text = node.as_string();
      if (text == nullptr) fail(where, key, "expected a string, got " + type_name(node), region);
      spec.text(scene) = text->get();
      return;
    }
    case Kind::Choice: {
      const auto* text = node.as_string();
      if (text == nullptr) fail(where, key, "expected a string, got " + type_name(node), region);
      try {
        spec.set_choice(scene, text->get());
      } catch (const InputError& error) {
        fail(where, key, error.what(), region);
      }
      return;
    }
    case Kind::Vector2: {
      const auto* array = node.as_array();
      if (array == nullptr || array->size() != 2) {
        fail(where, key,
             "expected an array of two numbers [x, y], got " +
                 (array == nullptr ? type_name(node)
                                   : "an array of " + std::to_string(array->size())),
             region);
      }
      Eigen::Vector2d& vector = spec.vector(scene);
      vector.x() = read_real(where, key, *array->get(0));
      vector.y() = read_real(where, key, *array->get(1));
      return;
    }
  }
}

void read_table(const toml::table& table, const std::string& prefix, Scene& scene,
                const Where& where, std::vector<std::string>& given) {
  for (const auto& [name, node] : table) {
    const std::string key = prefix.empty() ? std::string(name.str())
                                           : prefix + "." + std::string(name.str());
    if (is_table_name(key)) {
      if (!node.is_table()) {
        fail(where, key, "expected a table [" + key + "], got " + type_name(node),
             &name.source());
      }
      read_table(*node.as_table(), key, scene, where, given);
    } else if (const KeySpec* spec = find_spec(key)) {
      read_value(*spec, node, scene, where);
      given.push_back(key);
    } else {
      fail_unknown(where, key, node.is_table(), &name.source());
    }
  }
}

// One fluid and one C_M for the flight and the impact.
void synchronise(Scene& scene) {
  scene.collision.fluid_density = scene.fluid.density;
  scene.collision.added_mass_coefficient = scene.forces.added_mass_coefficient;
}

// ---------------------------------------------------------------------------
// Validation.

void require_positive(const Where& where, std::string_view key, double value,
                      std::string_view unit) {
  // Written as !(x > 0) so that NaN fails too.
  if (!(value > 0.0) || !std::isfinite(value)) {
    fail(where, key, "must be a finite number > 0 (" + std::string(unit) + "), got " + show(value));
  }
}

void require_non_negative(const Where& where, std::string_view key, double value,
                          std::string_view unit) {
  if (!(value >= 0.0) || !std::isfinite(value)) {
    fail(where, key,
         "must be a finite number >= 0 (" + std::string(unit) + "), got " + show(value));
  }
}

void require_finite(const Where& where, std::string_view key, double value,
                    std::string_view unit) {
  if (!std::isfinite(value)) {
    fail(where, key, "must be a finite number (" + std::string(unit) + "), got " + show(value));
  }
}

void require_count(const Where& where, std::string_view key, std::uint64_t value,
                   std::uint64_t minimum) {
  if (value < minimum || value > kMaxTomlInteger) {
    fail(where, key,
         "must be an integer in [" + std::to_string(minimum) + ", " +
             std::to_string(kMaxTomlInteger) + "], got " + std::to_string(value));
  }
}

// Runs a parameter struct's own validate() and, when it throws, finds the
// key to name: each field alone, copied into a base that is valid, reveals
// whether it is out of range by itself; when none is, the combination is
// (combination_key). The struct's own message is kept, so the ranges live
// in one place.
template <class T>
struct FieldProbe {
  std::string_view key;
  void (*copy)(const T& from, T& to);
  std::string_view note = {};  // appended to the struct's message
};

template <class T, std::size_t N>
void validate_fields(const Where& where, const T& value, const T& base,
                     const std::array<FieldProbe<T>, N>& probes, std::string_view combination_key) {
  try {
    value.validate();
  } catch (const InputError& whole) {
    for (const FieldProbe<T>& probe : probes) {
      T single = base;
      probe.copy(value, single);
      try {
        single.validate();
      } catch (const InputError& alone) {
        fail(where, probe.key, std::string(alone.what()) + std::string(probe.note));
      }
    }
    fail(where, combination_key, whole.what());
  }
}

void validate_flow(const Scene& scene, const Where& where) {
  const FlowParameters& flow = scene.flow;
  // Only saltation flies through the flow; the other stages need none.
  if (scene.run.stage != RunStage::Saltation && !flow.transport_stage &&
      flow.shear_velocity == 0.0) {
    return;
  }
  if (flow.transport_stage) {
    if (flow.shear_velocity != 0.0) {
      fail(where, "flow.shear_velocity",
           "given together with flow.transport_stage = " + show(*flow.transport_stage) +
               "; give the flow once, by u* (m/s) or by the transport stage");
    }
    require_non_negative(where, "flow.transport_stage", *flow.transport_stage, "dimensionless");
  } else if (flow.shear_velocity == 0.0) {
    fail(where, "flow.shear_velocity",
         "the scene gives no flow: give flow.shear_velocity (m/s) or flow.transport_stage");
  } else {
    require_positive(where, "flow.shear_velocity", flow.shear_velocity, "m/s");
  }
  // 0 in the Scene means "not given" (the bed's mean diameter); a file that
  // writes 0 or less asks for a wall without roughness, which the rough and
  // transitional laws cannot take.
  if ((where.gave("flow.roughness_height") && !(flow.roughness_height > 0.0)) ||
      !(flow.roughness_height >= 0.0) || !std::isfinite(flow.roughness_height)) {
    fail(where, "flow.roughness_height",
         "must be a finite number > 0 (m) when given (leave it out for bed.mean_diameter), got " +
             show(flow.roughness_height));
  }
  require_finite(where, "flow.zero_plane", flow.zero_plane, "m");
  if (!(flow.von_karman > 0.0 && flow.von_karman < 1.0)) {
    fail(where, "flow.von_karman", "must be in (0, 1), got " + show(flow.von_karman));
  }
  if (!(flow.bed_slope >= 0.0 && flow.bed_slope < kMaxBedSlope)) {
    fail(where, "flow.bed_slope",
         "must be in [0, pi/4) (rad), got " + show(flow.bed_slope));
  }
}

void validate_bed_model(const Scene& scene, const Where& where) {
  const BedModelParameters& m = scene.bed_model;
  if (m.impact_level) require_finite(where, "bed.impact_level", *m.impact_level, "m");
  if (m.lattice_origin && !(*m.lattice_origin >= 0.0 &&
                            *m.lattice_origin < scene.bed.mean_diameter)) {
    fail(where, "bed.lattice_origin",
         "must be in [0, bed.mean_diameter) = [0, " + show(scene.bed.mean_diameter) +
             ") (m) when given, got " + show(*m.lattice_origin));
  }
  require_positive(where, "bed.neighbour_spacing_ratio", m.neighbour_spacing_ratio,
                   "dimensionless");
  require_positive(where, "bed.placement_segment_ratio", m.placement_segment_ratio,
                   "dimensionless");
  require_positive(where, "collision.takeoff_speed_ratio", m.takeoff_speed_ratio,
                   "dimensionless");
  if (!(m.takeoff_angle > 0.0 && m.takeoff_angle < 0.5 * std::numbers::pi)) {
    fail(where, "collision.takeoff_angle",
         "must be in (0, pi/2) (rad), got " + show(m.takeoff_angle));
  }
  if (m.model != BedModel::Kharlamov && scene.run.stage != RunStage::Saltation) {
    fail(where, "bed.model",
         "is " + toml_string(bed_model_name(m.model)) +
             ", but the bed and collision stages study the paper's bed only: use "
             "\"kharlamov\" or run.stage = \"saltation\"");
  }
}

void validate_choices(const Scene& scene, const Where& where) {
  for (const KeySpec& spec : key_specs()) {
    if (spec.kind == Kind::Choice && spec.choice_name(scene).empty()) {
      fail(where, spec.key, "holds a value that has no name (a cast out of the enumeration)");
    }
  }
}

void validate_impl(const Scene& scene, const Where& where) {
  if (scene.name.empty()) fail(where, "name", "must not be empty");
  if (!is_valid_utf8(scene.name)) fail(where, "name", "must be UTF-8 text, as TOML is");
  require_count(where, "seed", scene.seed, 0);

  require_positive(where, "fluid.density", scene.fluid.density, "kg/m^3");
  require_positive(where, "fluid.kinematic_viscosity", scene.fluid.kinematic_viscosity, "m^2/s");

  validate_flow(scene, where);

  const GrainProperties grain{0.5 * scene.particle.diameter, scene.particle.density};
  validate_fields<GrainProperties, 2>(
      where, grain, GrainProperties{0.25e-3, 2650.0},
      {{{"particle.diameter", [](const GrainProperties& f, GrainProperties& t) { t.radius = f.radius; },
         " (radius = particle.diameter / 2)"},
        {"particle.density",
         [](const GrainProperties& f, GrainProperties& t) { t.density = f.density; }}}},
      "particle");
  if (!(scene.particle.density > scene.fluid.density)) {
    fail(where, "particle.density",
         "rho_s = " + show(scene.particle.density) + " kg/m^3 must exceed fluid.density = " +
             show(scene.fluid.density) +
             " kg/m^3: a grain no denser than the fluid does not settle, so it cannot saltate");
  }

  validate_fields<BedParameters, 3>(
      where, scene.bed, BedParameters{},
      {{{"bed.mean_diameter",
         [](const BedParameters& f, BedParameters& t) { t.mean_diameter = f.mean_diameter; }},
        {"bed.sigma_r", [](const BedParameters& f, BedParameters& t) { t.sigma_r = f.sigma_r; }},
        {"bed.elevation_sd_ratio",
         [](const BedParameters& f, BedParameters& t) {
           t.elevation_sd_ratio = f.elevation_sd_ratio;
         }}}},
      // The draw bounds are not scene keys; a Scene built in code can break them.
      "bed");

  validate_bed_model(scene, where);

  // parse_scene and set_scene_value keep these equal; a Scene built in code
  // must too, or flight and impact would see different fluids.
  if (scene.collision.fluid_density != scene.fluid.density) {
    fail(where, "collision.fluid_density",
         "is " + show(scene.collision.fluid_density) + " kg/m^3 but must equal fluid.density = " +
             show(scene.fluid.density) + " kg/m^3 (one fluid for flight and impact)");
  }
  if (scene.collision.added_mass_coefficient != scene.forces.added_mass_coefficient) {
    fail(where, "collision.added_mass_coefficient",
         "is " + show(scene.collision.added_mass_coefficient) +
             " but must equal forces.added_mass_coefficient = " +
             show(scene.forces.added_mass_coefficient) + " (one C_M for flight and impact)");
  }
  // Base: every field valid, and f_s = max with f_k = 0, so that a friction
  // alone is checked against its own range only, not against the other.
  ImpactParameters impact_base;
  impact_base.kinetic_friction = 0.0;
  impact_base.static_friction = std::numeric_limits<double>::max();
  using IP = ImpactParameters;
  validate_fields<IP, 6>(
      where, scene.collision, impact_base,
      {{{"collision.restitution", [](const IP& f, IP& t) { t.restitution = f.restitution; }},
        {"collision.kinetic_friction",
         [](const IP& f, IP& t) { t.kinetic_friction = f.kinetic_friction; }},
        {"collision.static_friction",
         [](const IP& f, IP& t) { t.static_friction = f.static_friction; }},
        {"fluid.density", [](const IP& f, IP& t) { t.fluid_density = f.fluid_density; }},
        {"collision.gamma", [](const IP& f, IP& t) { t.gamma = f.gamma; }},
        {"forces.added_mass_coefficient",
         [](const IP& f, IP& t) { t.added_mass_coefficient = f.added_mass_coefficient; }}}},
      // Only f_k > f_s fails as a combination; the message names both.
      "collision.kinetic_friction");

  require_non_negative(where, "forces.lift_coefficient", scene.forces.lift_coefficient,
                       "dimensionless");
  require_positive(where, "forces.gravity", scene.forces.gravity, "m/s^2");

  validate_choices(scene, where);
  require_positive(where, "numerics.step", scene.numerics.step, "s");
  if (!(scene.numerics.tolerance > 0.0 && scene.numerics.tolerance < kMaxTolerance)) {
    fail(where, "numerics.tolerance",
         "must be in (0, 0.1) (dimensionless), got " + show(scene.numerics.tolerance));
  }
  require_positive(where, "numerics.max_hop_duration", scene.numerics.max_hop_duration, "s");
  require_count(where, "numerics.max_steps_per_hop", scene.numerics.max_steps_per_hop, 1);

  require_count(where, "run.trajectories", scene.run.trajectories, 1);
  require_count(where, "run.hops", scene.run.hops, 1);
  if (scene.run.stage == RunStage::Bed && scene.run.hops < 2) {
    fail(where, "run.hops", "the bed stage builds beds of run.hops spheres: at least 2");
  }
  if (scene.run.stage == RunStage::Collision && !(scene.run.start.velocity.y() < 0.0)) {
    fail(where, "run.start.velocity",
         "the collision stage follows a straight descent from the start state: vy must be < 0 "
         "(m/s), got " + show(scene.run.start.velocity.y()));
  }
  const StartState& start = scene.run.start;
  require_finite(where, "run.start.height", start.height, "m");
  if (!std::isfinite(start.velocity.x()) || !std::isfinite(start.velocity.y())) {
    fail(where, "run.start.velocity",
         "must be two finite numbers (m/s), got [" + show(start.velocity.x()) + ", " +
             show(start.velocity.y()) + "]");
  }
  require_finite(where, "run.start.omega", start.omega, "rad/s");
  // The first section is built when the grain descends to the bed's
  // reachable top (section.hpp); a grain starting below it could already
  // overlap a sphere that no section holds yet.
  const double radius = 0.5 * scene.particle.diameter;
  const double reach = std::max(reachable_top_height(scene.bed),
                                model_reachable_top(scene.bed_model, scene.bed));
  const double lowest_start = reach + radius;
  if (!(start.height >= lowest_start)) {
    fail(where, "run.start.height",
         "y = " + show(start.height) +
             " m starts the grain inside the bed's reach: the centre must be at least at the "
             "highest top a bed sphere can have (or the impact level) plus the grain radius, " +
             show_short(reach) + " + " + show_short(radius) + " = " +
             show_short(lowest_start) + " m");
  }
}

}  // namespace

// ---------------------------------------------------------------------------

Scene parse_scene(std::string_view text, const std::string& source_name) {
  toml::table document;
  try {
    document = toml::parse(text, source_name);
  } catch (const toml::parse_error& error) {
    std::string message = source_name;
    const toml::source_position begin = error.source().begin;
    if (begin) {
      message += ":" + std::to_string(begin.line) + ":" + std::to_string(begin.column);
    }
    message += ": TOML syntax error: ";
    message += error.description();
    throw InputError(message);
  }

  std::vector<std::string> given;
  const Where where{source_name, &document, &given};
  Scene scene;
  read_table(document, "", scene, where, given);

  for (const std::string_view required : {"name", "seed"}) {
    if (!where.gave(required)) {
      fail(where, required, "missing: a scene file must give name (a string) and seed (an integer)");
    }
  }
  const bool by_shear = where.gave("flow.shear_velocity");
  const bool by_stage = where.gave("flow.transport_stage");
  if (by_shear && by_stage) {
    fail(where, "flow.shear_velocity",
         "given together with flow.transport_stage; give the flow once, by u* (m/s) or by the "
         "transport stage");
  }
  if (!by_shear && !by_stage && scene.run.stage == RunStage::Saltation) {
    fail(where, "flow.shear_velocity",
         "missing: the file must give the flow by flow.shear_velocity (m/s) or "
         "flow.transport_stage (dimensionless)");
  }

  synchronise(scene);
  validate_impl(scene, where);
  return scene;
}

Scene load_scene(const std::filesystem::path& file) {
  const std::string name = file.string();
  std::error_code code;
  if (std::filesystem::is_directory(file, code)) {
    throw InputError(name + ": is a directory, not a scene file");
  }
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(name + ": cannot open the scene file");
  std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  if (in.bad()) throw InputError(name + ": cannot read the scene file");
  return parse_scene(text, name);
}

void validate_scene(const Scene& scene, const std::string& source_name) {
  validate_impl(scene, Where{source_name});
}

void set_scene_value(Scene& scene, std::string_view key, std::string_view value) {
  static const std::string source = "set";
  const Where where{source};
  const KeySpec* spec = find_spec(key);
  if (spec == nullptr) {
    if (is_table_name(key)) {
      fail(where, key, "is a table; set one of its keys: " + keys_of_table(key));
    }
    fail_unknown(where, key, false, nullptr);
  }

  toml::table parsed;
  try {
    parsed = toml::parse("value = " + std::string(value), source);
  } catch (const toml::parse_error& error) {
    std::string what = "not a TOML value: `" + std::string(value) + "` (" +
                       std::string(error.description()) + ")";
    if ((spec->kind == Kind::Text || spec->kind == Kind::Choice) && !value.starts_with('"')) {
      what += "; strings need quotes, as in \"text\"";
    }
    fail(where, key, what);
  }
  // "0.5\nother = 1" would smuggle in a second key.
  const toml::node* node = parsed.get("value");
  if (parsed.size() != 1 || node == nullptr) {
    fail(where, key, "expected one TOML value, got `" + std::string(value) + "`");
  }

  Scene changed = scene;
  read_value(*spec, *node, changed, where);
  // The flow is given once: setting one way of giving it drops the other.
  if (spec->key == "flow.shear_velocity") changed.flow.transport_stage.reset();
  if (spec->key == "flow.transport_stage") changed.flow.shear_velocity = 0.0;
  const std::vector<std::string> given{std::string(spec->key)};
  synchronise(changed);
  validate_impl(changed, Where{source, nullptr, &given});
  scene = std::move(changed);
}

std::string scene_to_toml(const Scene& scene) {
  // The accessors take a Scene&; they only read here.
  Scene copy = scene;
  std::string out =
      "# saltbed scene (written by scene_to_toml). SI units; every key in docs/scenes.md.\n";
  std::string_view current_table;
  // Pads "key = value" so that the comments line up.
  constexpr std::size_t kCommentColumn = 40;
  const auto line = [&out](const std::string& assignment, std::string_view comment) {
    out += assignment;
    out += std::string(assignment.size() < kCommentColumn ? kCommentColumn - assignment.size() : 1,
                       ' ');
    out += "# ";
    out += comment;
    out += '\n';
  };
  for (const KeySpec& spec : key_specs()) {
    const std::string_view table = table_of(spec.key);
    if (table != current_table) {
      out += "\n[" + std::string(table) + "]\n";
      if (table == "effects") out += "# Gravity and buoyancy always act; these switch the rest.\n";
      current_table = table;
    }
    const std::string leaf(leaf_of(spec.key));
    // The flow is written the way it was given; k_s only when given.
    if (spec.key == "flow.shear_velocity" && copy.flow.transport_stage) {
      out += "# shear_velocity: computed from transport_stage\n";
      continue;
    }
    if (spec.key == "flow.transport_stage" && !copy.flow.transport_stage) continue;
    if (spec.key == "bed.lattice_origin" && !copy.bed_model.lattice_origin) {
      out += "# lattice_origin: not given, uniform per trajectory\n";
      continue;
    }
    if (spec.key == "bed.impact_level" && !copy.bed_model.impact_level) {
      out += "# impact_level: not given, bed.mean_diameter / 2\n";
      continue;
    }
    if (spec.key == "flow.roughness_height" && copy.flow.roughness_height == 0.0) {
      out += "# roughness_height: not given, bed.mean_diameter\n";
      continue;
    }
    std::string value;
    switch (spec.kind) {
      case Kind::Real: value = toml_real(spec.real(copy)); break;
      case Kind::OptionalReal: value = toml_real(*spec.optional_real(copy)); break;
      case Kind::Count: value = std::to_string(spec.count(copy)); break;
      case Kind::Boolean: value = spec.boolean(copy) ? "true" : "false"; break;
      case Kind::Text: value = toml_string(spec.text(copy)); break;
      case Kind::Choice: value = toml_string(spec.choice_name(copy)); break;
      case Kind::Vector2: {
        const Eigen::Vector2d& vector = spec.vector(copy);
        value = "[" + toml_real(vector.x()) + ", " + toml_real(vector.y()) + "]";
        break;
      }
    }
    line(leaf + " = " + value, spec.comment);
  }
  return out;
}

}  // namespace saltbed
