#pragma once
// The level models' common part: the draw loop of the models that draw the
// collision's geometry at the impact level. Internal to the engine; the
// level bed itself is make_level_bed (bed_families.hpp, level_bed.cpp).

#include <functional>
#include <optional>

#include "bed_families.hpp"
#include "saltbed/bed/level_contact.hpp"
#include "saltbed/random_stream.hpp"

namespace saltbed::bed {

// The models that draw the collision's geometry at the level and leave the
// rest to the impulse law (Nino & Garcia, Loukertchenko et al.): a draw for
// a grain descending at incidence theta (rad, below the horizontal), from
// the hop's stream; none asks for another draw.
using LevelDraw =
    std::function<std::optional<DrawnContact>(double theta, RandomStream& stream)>;
// The collision from such draws: the geometry mirrored for a grain moving
// upstream, the bed particle implied at the grain's centre minus the
// offset, and the paper's impulse law on it.
CollisionRecord drawn_level_collision(const HopContext& context, double t,
                                      const GrainState& before, const LevelDraw& draw);

}  // namespace saltbed::bed
