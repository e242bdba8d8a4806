#pragma once
// The factories of the bed interactions (bed_interaction.hpp), one per
// model file, that the bed-model table (bed_model.cpp) names. Internal to
// the engine.

#include <memory>

#include "saltbed/bed_interaction.hpp"

namespace saltbed::bed {

// Sphere beds: Kharlamov's sections and Sekine & Kikkawa's lattice
// (sphere_bed.cpp; the section's spheres come from the model, section.hpp).
std::unique_ptr<BedInteraction> make_sphere_bed(const SaltationSetup& setup);
// Level models, one file each.
std::unique_ptr<BedInteraction> make_nino_garcia_bed(const SaltationSetup& setup);
std::unique_ptr<BedInteraction> make_loukertchenko_bed(const SaltationSetup& setup);
std::unique_ptr<BedInteraction> make_lee_hsu_bed(const SaltationSetup& setup);

}  // namespace saltbed::bed
