#pragma once
// The level models' common part (bed_interaction.hpp): no bed is built; an
// impact happens when the grain's lowest point descends to the impact
// level (bed_model.hpp impact_level), where the model makes the collision.
// Internal to the engine.

#include <functional>
#include <optional>

#include "saltbed/bed_interaction.hpp"
#include "saltbed/level_contact.hpp"
#include "saltbed/random_stream.hpp"

namespace saltbed::bed {

class LevelBed : public BedInteraction {
 public:
  // A rebound that still descends: no bed geometry stops it, so the grain
  // collides again at once, with a new draw (a hop of zero length; the
  // short-hop rule of SaltationLimits brings a grain that keeps doing this
  // to rest).
  BedVerdict at_hop_start(const HopContext& context, double t,
                          const FlightState& state) const override;
  // The first descent of the lowest point through the level on the step.
  BedVerdict search_step(const HopContext& context, const StepPath& step,
                         double top_time) override;
  // Level models keep no state.
  bool same_state(const BedInteraction& other) const override;

 protected:
  // The collision of a grain whose lowest point reaches the impact level at
  // time t in state `before`. Throws LimitError when the model can draw no
  // collision the grain approaches.
  virtual CollisionRecord collide(const HopContext& context, double t,
                                  const GrainState& before) const = 0;
};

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
