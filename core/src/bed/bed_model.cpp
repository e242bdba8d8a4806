#include "saltbed/bed/bed_model.hpp"

#include <array>
#include <cmath>
#include <memory>
#include <numbers>
#include <string>

#include "bed_families.hpp"
#include "saltbed/bed/bed_interaction.hpp"
#include "saltbed/error.hpp"
#include "saltbed/section/section.hpp"

namespace saltbed {

namespace {

// Trigger heights (m): where a descending grain's lowest point starts the
// model's impact search.
// Kharlamov: the highest top a sphere can have (elevation and radius are
// bounded by kMaxNormalDeviate), so that no contact is missed; the paper's
// algorithm: its 3 sigma_y.
double kharlamov_trigger(const BedModelParameters& /*m*/, const BedParameters& bed,
                         SectionStart start) {
  return start == SectionStart::Paper ? paper_trigger_height(bed) : reachable_top_height(bed);
}
// Sekine & Kikkawa: equal spheres, only the elevation is random.
double lattice_trigger(const BedModelParameters& /*m*/, const BedParameters& bed,
                       SectionStart /*start*/) {
  return kMaxNormalDeviate * bed.elevation_sd() + bed.mean_radius();
}
// Level models: their impact level.
double level_trigger(const BedModelParameters& m, const BedParameters& bed,
                     SectionStart /*start*/) {
  return impact_level(m, bed);
}

// One row per bed model: adding a model is its file in core/src/bed/ and a
// row here.
struct ModelEntry {
  BedModel model;
  std::string_view name;
  std::string_view citation;
  bool contact_geometry;  // every impact has a collision angle and a normal
  double (*trigger_height)(const BedModelParameters&, const BedParameters&, SectionStart);
  // Level models: the collision at the level; none: a sphere bed (the
  // first family, whose spheres Section takes from the model).
  bed::LevelCollision level_collision;
};

const std::array<ModelEntry, kBedModelCount> kModels{{
    {BedModel::Kharlamov, "kharlamov", "Kharlamov (the paper)", true, &kharlamov_trigger,
     nullptr},
    {BedModel::SekineKikkawa, "sekine_kikkawa", "Sekine & Kikkawa (1992)", true,
     &lattice_trigger, nullptr},
    {BedModel::NinoGarcia, "nino_garcia", "Nino & Garcia (1994)", true, &level_trigger,
     &bed::nino_garcia_collision},
    {BedModel::Loukertchenko, "loukertchenko", "Loukertchenko et al. (2002)", true,
     &level_trigger, &bed::loukertchenko_collision},
    {BedModel::LeeHsu, "lee_hsu", "Lee & Hsu (1994)", false, &level_trigger,
     &bed::lee_hsu_collision},
}};

// The models in the table's order, the paper's first.
const std::array<BedModel, kBedModelCount> kOrder = [] {
  std::array<BedModel, kBedModelCount> order{};
  for (std::size_t i = 0; i < kModels.size(); ++i) order[i] = kModels[i].model;
  return order;
}();

const ModelEntry& entry(BedModel model) {
  for (const ModelEntry& e : kModels) {
    if (e.model == model) return e;
  }
  throw InputError("bed model " + std::to_string(static_cast<int>(model)) + " has no name");
}

}  // namespace

std::string_view bed_model_name(BedModel model) { return entry(model).name; }

std::string_view bed_model_citation(BedModel model) { return entry(model).citation; }

BedModel parse_bed_model(std::string_view name) {
  std::string accepted;
  for (std::size_t i = 0; i < kModels.size(); ++i) {
    if (kModels[i].name == name) return kModels[i].model;
    if (i > 0) accepted.append(i + 1 == kModels.size() ? " or " : ", ");
    accepted.append(1, '"').append(kModels[i].name).append(1, '"');
  }
  std::string message = "bed model must be ";
  message.append(accepted).append(", got \"").append(name).append("\"");
  throw InputError(message);
}

const BedModel* all_bed_models() { return kOrder.data(); }

bool has_bed_spheres(BedModel model) { return entry(model).level_collision == nullptr; }

bool has_contact_geometry(BedModel model) { return entry(model).contact_geometry; }

double impact_level(const BedModelParameters& parameters, const BedParameters& bed) {
  return parameters.impact_level.value_or(bed.mean_radius());
}

double model_reachable_top(const BedModelParameters& parameters, const BedParameters& bed) {
  return model_trigger_height(parameters, bed, SectionStart::Stationary);
}

double model_trigger_height(const BedModelParameters& parameters, const BedParameters& bed,
                            SectionStart start) {
  return entry(parameters.model).trigger_height(parameters, bed, start);
}

std::unique_ptr<BedInteraction> make_bed_interaction(const SaltationSetup& setup) {
  const ModelEntry& e = entry(setup.scene().bed_model.model);
  return e.level_collision ? bed::make_level_bed(e.level_collision) : bed::make_sphere_bed();
}

void validate(const BedModelParameters& parameters) {
  (void)entry(parameters.model);
  if (parameters.lattice_origin && !(std::isfinite(*parameters.lattice_origin) &&
                                     *parameters.lattice_origin >= 0.0)) {
    throw InputError("bed.lattice_origin must be a finite x (m) >= 0 when given");
  }
  if (parameters.impact_level && !std::isfinite(*parameters.impact_level)) {
    throw InputError("bed.impact_level must be a finite elevation (m) when given");
  }
  if (!(parameters.neighbour_spacing_ratio > 0.0) ||
      !std::isfinite(parameters.neighbour_spacing_ratio)) {
    throw InputError("bed.neighbour_spacing_ratio must be a finite number > 0 (dimensionless)");
  }
  if (!(parameters.placement_segment_ratio > 0.0) ||
      !std::isfinite(parameters.placement_segment_ratio)) {
    throw InputError("bed.placement_segment_ratio must be a finite number > 0 (dimensionless)");
  }
  if (!(parameters.takeoff_speed_ratio > 0.0) || !std::isfinite(parameters.takeoff_speed_ratio)) {
    throw InputError("collision.takeoff_speed_ratio must be a finite number > 0 (dimensionless)");
  }
  if (!(parameters.takeoff_angle > 0.0 && parameters.takeoff_angle < 0.5 * std::numbers::pi)) {
    throw InputError("collision.takeoff_angle must be in (0, pi/2) (rad)");
  }
}

}  // namespace saltbed
