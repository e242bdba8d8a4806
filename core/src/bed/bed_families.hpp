#pragma once
// The two families of bed interactions (bed_interaction.hpp) and the level
// models' collisions, one per model file, that the bed-model table
// (bed_model.cpp) names. Internal to the engine.

#include <memory>

#include "saltbed/bed/bed_interaction.hpp"

namespace saltbed::bed {

// Sphere beds: Kharlamov's sections and Sekine & Kikkawa's lattice
// (sphere_bed.cpp; the section's spheres come from the model, section.hpp).
std::unique_ptr<BedInteraction> make_sphere_bed();

// Level models (level_bed.cpp): the collision of a grain whose lowest point
// reaches the impact level at time t in state `before`. Throws LimitError
// when the model can draw no collision the grain approaches.
using LevelCollision = CollisionRecord (*)(const HopContext& context, double t,
                                           const GrainState& before);
std::unique_ptr<BedInteraction> make_level_bed(LevelCollision collide);

// The level models' collisions, one file each.
CollisionRecord nino_garcia_collision(const HopContext& context, double t,
                                      const GrainState& before);
CollisionRecord loukertchenko_collision(const HopContext& context, double t,
                                        const GrainState& before);
CollisionRecord lee_hsu_collision(const HopContext& context, double t, const GrainState& before);

}  // namespace saltbed::bed
