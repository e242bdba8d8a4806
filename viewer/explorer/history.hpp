#pragma once
// What the explorer has computed of one trajectory: the hops with their
// sampled paths, the impacts and the spheres of every section the grain
// met. Plain data, drawn by view_drawing.hpp and written by export.hpp.
//
// Positions. The explorer counts the calls of TrajectoryStepper::advance:
// position p is the state after p calls (0 is the start state). Every hop,
// impact and section remembers the position where it began, so that the
// timeline, the collision table and the drawing can all be cut at the
// cursor.

#include <cstdint>
#include <optional>
#include <vector>

#include "saltbed/bed/outline.hpp"
#include "saltbed/sphere.hpp"
#include "saltbed/trajectory/saltation.hpp"

namespace saltbed::explorer {

// A point of the grain centre's path, relative to its hop's start (float:
// a few nanometres at the scale of a hop, far below a pixel; halves the
// memory of a long history).
struct PathSample {
  float t;  // s since the hop's take-off
  float x;  // m from the hop's take-off x
  float y;  // m, paper frame
};

struct HopTrack {
  HopRecord record;              // complete once ended
  bool ended = false;
  std::uint64_t first_position = 0;  // the position at its take-off
  std::uint64_t end_position = 0;    // the position at its end, once ended
  std::size_t segment = 0;           // the scene segment it flew in
  std::vector<PathSample> path;      // take-off first; the impact last once ended
  std::optional<std::size_t> impact;  // index into History::impacts
  // Wall-clock time the frontier spent computing it (s): what a hop costs
  // with the segment's numerics; not part of the reproducible output.
  double compute_seconds = 0.0;
};

struct ImpactTrack {
  ImpactRecord record;  // without the section snapshot
  std::uint64_t position = 0;  // the position right after the impact
  // Index into History::sections; none for a level model (bed_model.hpp),
  // which builds no section: its bed particle is implied, or absent.
  std::optional<std::size_t> section;
};

// A section as far as it was built (its spheres only grow: the explorer
// keeps what the engine forgets behind the grain).
struct SectionTrack {
  std::uint64_t number = 0;          // k of its stream (seed, SectionDraws, trajectory, k)
  std::uint64_t first_position = 0;  // the position at which it was built
  double anchor_x = 0.0;             // m
  Interval start_segment;            // where its first sphere was placed (length l)
  std::vector<Sphere> spheres;       // by x
};

struct History {
  std::vector<HopTrack> hops;
  std::vector<ImpactTrack> impacts;
  std::vector<SectionTrack> sections;
  std::uint64_t sphere_count = 0;
  std::uint64_t sample_count = 0;

  // Bytes held (for the limits and the report).
  std::uint64_t bytes() const;
  // The hop in flight at `position` (the last whose first_position <= it).
  std::size_t hop_at(std::uint64_t position) const;
  // The last impact at or before `position`, if any.
  std::optional<std::size_t> impact_at_or_before(std::uint64_t position) const;
  // Drops the hops that took off at or after `position` and the impacts
  // and sections that began after it (call with a hop's first_position:
  // the impact that ended the hop before it stays).
  void truncate_from(std::uint64_t position);
};

}  // namespace saltbed::explorer
