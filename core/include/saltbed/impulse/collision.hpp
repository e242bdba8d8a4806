#pragma once
// One collision of a descending grain with the local bed section, from the
// trigger that builds the section to the impulse law's answer, kept as a
// record that figures, the viewer and the statistics read.

#include <Eigen/Core>

#include <cstdint>
#include <optional>
#include <vector>

#include "saltbed/contact/contact.hpp"
#include "saltbed/contact/path.hpp"
#include "saltbed/impulse/impulse_law.hpp"
#include "saltbed/section/section.hpp"
#include "saltbed/sphere.hpp"

namespace saltbed {

// The section as it stood when the grain struck it.
struct SectionSnapshot {
  SectionStart start = SectionStart::Stationary;
  double anchor_x = 0.0;     // grain centre x when the section was built
  Interval start_segment;    // where the first sphere was placed uniformly
  std::vector<Sphere> spheres;
};

struct CollisionRecord {
  double trigger_time = 0.0;  // when the grain's lowest point reached the trigger height
  double time = 0.0;          // time of the impact on the path
  std::size_t bed_sphere = 0;  // index into section.spheres
  Sphere bed;                  // the sphere struck
  GrainState before;           // centre, velocity and spin just before the impact
  ImpactResult impact;         // contact point, n, tau, alpha, after-state, stick/slip, impulses
  // > 0 when the section was built under a grain that already overlapped a
  // sphere (possible with the paper's trigger): the overlap depth (length).
  // The impact is then resolved with the grain moved out along n to touch.
  double overlap_at_trigger = 0.0;
  SectionSnapshot section;
  // False for a fixed take-off (ImpactMode::FixedTakeoff, a model without
  // contact geometry): alpha, the normal and the bed sphere mean nothing then.
  bool has_geometry() const { return impact.mode != ImpactMode::FixedTakeoff; }
};

struct CollisionSearchOptions {
  SectionTrigger trigger = SectionTrigger::Reachable;
  ContactOptions contact;
  // Bound on the chunks of path searched after the trigger (each chunk
  // moves the grain about one mean diameter): a path that neither touches
  // the bed nor ends within this many diameters is reported.
  std::uint64_t max_chunks = 100000;
};

// The grain: radius, density and spin (rad per time unit) at t_start, its
// centre following `path`.
struct Grain {
  GrainProperties properties;
  double omega = 0.0;
};

// The section a descending grain builds, and its first contact with it.
struct SectionContact {
  double trigger_time = 0.0;  // when the section was built
  Section section;
  std::optional<Contact> contact;  // none: the path ended first
};

// Follows `path` from t_start to t_limit; builds the section (stream indices
// index_a, index_b) when the lowest point of a grain of radius grain_radius
// reaches the trigger height while descending, grows it ahead of the grain,
// and finds the first contact. None when the path never reaches the trigger.
// Throws LimitError when the path leaves the section's complete part
// upstream, or the section or the number of chunks exceeds its bound.
std::optional<SectionContact> contact_on_path(const Path& path, double t_start, double t_limit,
                                              double grain_radius,
                                              const SectionParameters& section,
                                              std::uint64_t seed, std::uint64_t index_a,
                                              std::uint64_t index_b,
                                              const CollisionSearchOptions& options = {});

// Follows `path` from t_start to t_limit; builds the section (stream indices
// index_a, index_b) when the grain's lowest point reaches the trigger height
// while descending; returns the first collision, or none when the path ends
// first. The spin is taken as constant over the path (closed-form flights);
// the saltation engine passes its own.
std::optional<CollisionRecord> collide_on_path(const Path& path, double t_start, double t_limit,
                                               const Grain& grain,
                                               const ImpactParameters& impact,
                                               const SectionParameters& section,
                                               std::uint64_t seed, std::uint64_t index_a,
                                               std::uint64_t index_b,
                                               const CollisionSearchOptions& options = {});

// The first time on [t0, t1] at which the path's y falls to `level` or
// below, or none. Exact in the same sense as first_contact.
std::optional<double> first_time_at_or_below(const Path& path, double level, double t0, double t1,
                                             const ContactOptions& options = {});

}  // namespace saltbed
