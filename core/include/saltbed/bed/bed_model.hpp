#pragma once
// The bed and collision models a scene can choose: the paper's and the four
// it reviews in its introduction (Kharlamov, section 1), each reduced to
// the same 2D frame, flow, grain and impulse law so that they can be run
// side by side on the same seeds (`saltbed compare`, docs/models.md).
//
// Two families:
// - sphere beds (kharlamov, sekine_kikkawa): bed spheres
//   exist in the section under the grain, the contact is located on the
//   flight path (eq. 3) and the paper's impulse law (eqs. 7 to 11) acts on
//   the sphere struck;
// - level models (nino_garcia, loukertchenko, lee_hsu): no bed is built;
//   an impact happens when the grain's lowest point descends to the impact
//   level, where the model draws the collision angle from the incoming
//   velocity (the normal for the impulse law, the bed particle implied at
//   the grain's centre minus R n) or, for Lee & Hsu, the take-off itself.
//
// Each choice the original descriptions leave open is a parameter of
// BedModelParameters, named in docs/models.md. Each model is one file of
// core/src/bed/ behind the BedInteraction interface (bed_interaction.hpp)
// and one row of the table in bed_model.cpp; the geometry of each is
// public in its own header (lattice_row.hpp, nino_garcia.hpp,
// loukertchenko.hpp, lee_hsu.hpp).

#include <optional>
#include <string_view>

#include "saltbed/bed/bed_parameters.hpp"

namespace saltbed {

enum class BedModel {
  // Kharlamov (the paper): dense bed of Gaussian radii and elevations, built
  // as a local section under each descent (eqs. 1, 2, 5).
  Kharlamov,
  // Sekine & Kikkawa (1992), reduced to 2D: equal spheres of diameter
  // d_b = bed.mean_diameter at x_i = x_0 + i d_b (their cubic packing, the
  // grain moving in the plane of one row), elevations Gaussian with the same
  // sigma_y. The bed is fixed along the whole path of a trajectory: the
  // elevation of sphere i is a pure function of (seed, trajectory, i), and
  // the lattice origin x_0 is uniform on [0, d_b) per trajectory (or fixed:
  // BedModelParameters::lattice_origin).
  SekineKikkawa,
  // Nino & Garcia (1994): no bed geometry. At the impact level the collision
  // angle follows from the incidence angle and a point drawn uniformly on
  // the vertical through the bed particle's centre, within the range in
  // which the grain's straight incoming path strikes that particle and
  // clears its upstream neighbour (nino_garcia_contact).
  NinoGarcia,
  // Loukertchenko et al. (2002): at the impact level, one bed particle of
  // random (Gaussian, bed.sigma_r) diameter, its centre placed uniformly on
  // a horizontal segment that starts where the grain's incoming path would
  // just graze it; the collision's angle and height on the particle follow
  // (loukertchenko_contact).
  Loukertchenko,
  // Lee & Hsu (1994): no impact law. At the impact level every hop takes
  // off again at takeoff_speed_ratio u* and takeoff_angle.
  LeeHsu,
};
inline constexpr int kBedModelCount = 5;

// "kharlamov", "sekine_kikkawa", "nino_garcia", "loukertchenko", "lee_hsu".
std::string_view bed_model_name(BedModel model);
// The reference of the model, as docs and figure legends cite it.
std::string_view bed_model_citation(BedModel model);
// Throws InputError naming the accepted values.
BedModel parse_bed_model(std::string_view name);
// The five models in a fixed order, the paper's first.
const BedModel* all_bed_models();  // kBedModelCount entries

// Whether the bed is made of spheres the grain strikes (the first family).
bool has_bed_spheres(BedModel model);
// Whether an impact has a contact geometry (collision angle, normal, a bed
// sphere real or implied): every model but Lee & Hsu.
bool has_contact_geometry(BedModel model);

struct BedModelParameters {
  BedModel model = BedModel::Kharlamov;
  // Level models: the elevation (m, paper frame) of the bed surface that the
  // grain's lowest point reaches at an impact. Not given: the crest of a bed
  // sphere of mean size at the mean elevation, bed.mean_diameter / 2
  // (impact_level()).
  std::optional<double> impact_level;
  // Sekine & Kikkawa: the lattice origin x_0 (m, in [0, d_b)), the same in
  // every trajectory. Not given: uniform on [0, d_b) per trajectory, so
  // that trajectories see independent placements of the lattice.
  std::optional<double> lattice_origin;
  // Nino & Garcia: the distance (in bed.mean_diameter) from the bed particle
  // to its upstream neighbour at the same elevation, which shields the lower
  // part of it: the random point's range is this times tan(incidence) long.
  // 1: closely packed equal particles. > 0.
  double neighbour_spacing_ratio = 1.0;
  // Loukertchenko et al.: length of the horizontal placement segment, in
  // bed.mean_diameter. 1: the bed particle is uniformly placed anywhere on
  // one mean spacing of the bed. > 0.
  double placement_segment_ratio = 1.0;
  // Lee & Hsu: take-off speed over u* (2 in Lee & Hsu 1994), > 0, and the
  // take-off angle above the bed (rad; pi/4 in Lee & Hsu 1994), in (0, pi/2).
  double takeoff_speed_ratio = 2.0;
  double takeoff_angle = 0.78539816339744831;

  bool operator==(const BedModelParameters&) const = default;
};

// The level models' bed surface (m): the given impact_level, else d_mean / 2.
double impact_level(const BedModelParameters& parameters, const BedParameters& bed);

// The highest top (m) any bed sphere of the model can have: the height at
// which a descending grain's lowest point must meet its section so that no
// contact is missed. Level models: their impact level.
double model_reachable_top(const BedModelParameters& parameters, const BedParameters& bed);

// Where a descending grain's lowest point starts the model's impact search
// (m, paper frame): model_reachable_top, except for the paper's own
// algorithm (Kharlamov with section_start = "paper"), which builds its
// section at 3 sigma_y (section.hpp paper_trigger_height).
enum class SectionStart;
double model_trigger_height(const BedModelParameters& parameters, const BedParameters& bed,
                            SectionStart start);

// Throws InputError naming the field and its range.
void validate(const BedModelParameters& parameters);

}  // namespace saltbed
