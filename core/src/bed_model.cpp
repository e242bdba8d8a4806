#include "saltbed/bed_model.hpp"

#include <array>
#include <cmath>
#include <numbers>
#include <string>

#include "saltbed/error.hpp"
#include "saltbed/random_stream.hpp"

namespace saltbed {

namespace {

struct ModelEntry {
  BedModel model;
  std::string_view name;
  std::string_view citation;
};

constexpr std::array<ModelEntry, kBedModelCount> kModels{{
    {BedModel::Kharlamov, "kharlamov", "Kharlamov (the paper)"},
    {BedModel::SekineKikkawa, "sekine_kikkawa", "Sekine & Kikkawa (1992)"},
    {BedModel::NinoGarcia, "nino_garcia", "Nino & Garcia (1994)"},
    {BedModel::Loukertchenko, "loukertchenko", "Loukertchenko et al. (2002)"},
    {BedModel::LeeHsu, "lee_hsu", "Lee & Hsu (1994)"},
}};

constexpr std::array<BedModel, kBedModelCount> kOrder{
    BedModel::Kharlamov, BedModel::SekineKikkawa, BedModel::NinoGarcia,
    BedModel::Loukertchenko, BedModel::LeeHsu};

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

bool has_bed_spheres(BedModel model) {
  return model == BedModel::Kharlamov || model == BedModel::SekineKikkawa;
}

bool has_contact_geometry(BedModel model) { return model != BedModel::LeeHsu; }

double impact_level(const BedModelParameters& parameters, const BedParameters& bed) {
  return parameters.impact_level.value_or(bed.mean_radius());
}

double model_reachable_top(const BedModelParameters& parameters, const BedParameters& bed) {
  switch (parameters.model) {
    case BedModel::Kharlamov:
      return kMaxNormalDeviate * bed.elevation_sd() + bed.max_radius();
    case BedModel::SekineKikkawa:
      // Equal spheres: only the elevation is random.
      return kMaxNormalDeviate * bed.elevation_sd() + bed.mean_radius();
    case BedModel::Loukertchenko:
    case BedModel::NinoGarcia:
    case BedModel::LeeHsu:
      return impact_level(parameters, bed);
  }
  return 0.0;
}

LevelContact straight_path_contact(double theta, double b, double contact_distance) {
  // The path: direction u = (cos theta, -sin theta), its normal on the upper
  // side p = (sin theta, cos theta). The first touch is at b p - s u with
  // s = sqrt(R^2 - b^2) still to go to the point nearest the centre.
  const double R = contact_distance;
  const Eigen::Vector2d u(std::cos(theta), -std::sin(theta));
  const Eigen::Vector2d p(std::sin(theta), std::cos(theta));
  const double s = std::sqrt(std::max(0.0, R * R - b * b));
  LevelContact contact;
  contact.offset = b * p - s * u;
  contact.alpha = std::atan2(-contact.offset.x(), contact.offset.y());
  return contact;
}

LevelContact nino_garcia_contact(double theta, double zeta, double contact_distance,
                                 double spacing) {
  // A path passing the bed centre at signed distance b crosses the centre's
  // vertical at height h = b / cos theta. It touches the particle for
  // b <= R and clears the upstream neighbour (centre at -spacing on the
  // same level) for b >= R - spacing sin theta. h uniform on its range
  // (Nino & Garcia's random point) is b uniform on
  // [max(-R, R - spacing sin theta), R].
  const double R = contact_distance;
  const double b_low = std::max(-R, R - spacing * std::sin(theta));
  return straight_path_contact(theta, b_low + zeta * (R - b_low), R);
}

DrawnContact loukertchenko_contact(double theta, double radius_deviate, double zeta,
                                   double grain_radius, const BedParameters& bed,
                                   double segment_length) {
  const double r_b = bed.mean_radius() + bed.radius_sd() * radius_deviate;
  const double R = grain_radius + r_b;
  // A particle centred a distance dx downstream of the grazing position
  // lies b = R - dx sin(theta) from the path: dx uniform on the segment is
  // b uniform on [R - segment sin theta, R], cut at -R (a segment longer
  // than the particle's shadow on the level of its centre).
  const double b_low = std::max(-R, R - segment_length * std::sin(theta));
  DrawnContact drawn;
  drawn.contact = straight_path_contact(theta, R - zeta * (R - b_low), R);  // zeta = 0: a graze
  drawn.bed_radius = r_b;
  return drawn;
}

Sphere lattice_sphere(std::int64_t i, double x0, double elevation_deviate,
                      const BedParameters& bed) {
  return {x0 + static_cast<double>(i) * bed.mean_diameter, elevation_deviate * bed.elevation_sd(),
          bed.mean_radius()};
}

Eigen::Vector2d lee_hsu_takeoff(const BedModelParameters& parameters, double shear_velocity) {
  const double speed = parameters.takeoff_speed_ratio * shear_velocity;
  return {speed * std::cos(parameters.takeoff_angle), speed * std::sin(parameters.takeoff_angle)};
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
