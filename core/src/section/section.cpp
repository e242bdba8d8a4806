#include "saltbed/section/section.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "saltbed/error.hpp"
#include "saltbed/random_stream.hpp"
#include "saltbed/scene/descriptors.hpp"
#include "saltbed/studies/table1.hpp"

namespace saltbed {

// The names are the section-start descriptors' (descriptors.hpp).
std::string_view section_start_name(SectionStart start) {
  return descriptor_name(kSectionStartDescriptors, start);
}

SectionStart parse_section_start(std::string_view name) {
  if (const auto* row = find_descriptor_named(kSectionStartDescriptors, name)) return row->value;
  throw InputError("section start must be \"stationary\" or \"paper\", got \"" +
                   std::string(name) + "\"");
}

void SectionParameters::validate() const {
  bed.validate();
  if (!(segment_length > 0.0) || !std::isfinite(segment_length)) {
    throw InputError("section segment_length l must be a finite number > 0 (use "
                     "estimate_segment_length), got " + std::to_string(segment_length));
  }
  if (!(warmup_diameters >= 0.0) || !std::isfinite(warmup_diameters)) {
    throw InputError("section warmup_diameters must be a finite number >= 0, got " +
                     std::to_string(warmup_diameters));
  }
  if (max_spheres < 2) throw InputError("section max_spheres must be >= 2");
}

double estimate_segment_length(const BedParameters& bed, std::uint64_t seed, unsigned threads) {
  Table1Options options;
  options.bed = bed;
  options.seed = seed;
  options.threads = threads;
  return compute_table1_row(bed.sigma_r, options).l_over_d * bed.mean_diameter;
}

double paper_trigger_height(const BedParameters& bed) { return 3.0 * bed.elevation_sd(); }

double reachable_top_height(const BedParameters& bed) {
  return kMaxNormalDeviate * bed.elevation_sd() + bed.max_radius();
}

namespace {

// The first sphere's x: uniform on a segment of length l ending at `end`.
Interval start_segment_for(const SectionParameters& p, double anchor_x) {
  // The lattice exists everywhere: it always starts upstream of the grain.
  const double end = p.start == SectionStart::Paper && p.model == BedModel::Kharlamov
                         ? anchor_x
                         : anchor_x - p.warmup_diameters * p.bed.mean_diameter;
  return {end - p.segment_length, end};
}

double draw_first_x(const Interval& segment, std::uint64_t seed, std::uint64_t a,
                    std::uint64_t b) {
  RandomStream stream(seed, StreamPurpose::SectionStart, a, b);
  return segment.lo + stream.next_uniform() * segment.width();
}

// The model's source of spheres, starting in `segment`. The lattice exists
// everywhere: one row for the whole trajectory index_a, from its first
// sphere at or upstream of the segment's end, so that the section is
// complete near the anchor; the segment shrinks to that sphere's centre.
std::variant<BedGenerator, LatticeRow> sphere_source(const SectionParameters& p,
                                                     Interval& segment, std::uint64_t seed,
                                                     std::uint64_t index_a,
                                                     std::uint64_t index_b) {
  if (p.model == BedModel::SekineKikkawa) {
    LatticeRow row(p.bed, p.lattice_origin, seed, index_a, segment.hi);
    segment = {row.first_x(), row.first_x()};
    return row;
  }
  return BedGenerator(p.bed, RandomStream(seed, StreamPurpose::SectionDraws, index_a, index_b),
                      draw_first_x(segment, seed, index_a, index_b));
}

void require_sphere_bed(const SectionParameters& p) {
  if (!has_bed_spheres(p.model)) {
    throw InputError("section: the bed model " + std::string(bed_model_name(p.model)) +
                     " builds no bed section");
  }
}

}  // namespace

Section::Section(const SectionParameters& parameters, double anchor_x, std::uint64_t seed,
                 std::uint64_t index_a, std::uint64_t index_b)
    : parameters_((parameters.validate(), parameters)),
      anchor_x_(anchor_x),
      start_segment_(start_segment_for(parameters, anchor_x)),
      max_radius_(parameters.model == BedModel::SekineKikkawa ? parameters.bed.mean_radius()
                                                              : parameters.bed.max_radius()),
      source_((require_sphere_bed(parameters),
               sphere_source(parameters, start_segment_, seed, index_a, index_b))) {
  spheres_.push_back(next_sphere());
  first_x_ = spheres_.front().x;
}

Sphere Section::next_sphere() {
  return std::visit([](auto& source) { return source.next(); }, source_);
}

void Section::extend_to(double x, double grain_radius) {
  // A sphere not yet built lies at or downstream of the last one and has a
  // radius of at most max_radius_, so it reaches no grain centre upstream of
  // last.x - max_radius_ - grain_radius.
  while (spheres_.back().x - max_radius_ - grain_radius <= x) {
    if (spheres_.size() >= parameters_.max_spheres) {
      throw LimitError("section: more than " + std::to_string(parameters_.max_spheres) +
                       " spheres (max_spheres) would be needed to reach x = " +
                       std::to_string(x) + " from the anchor at " + std::to_string(anchor_x_));
    }
    spheres_.push_back(next_sphere());
  }
}

void Section::discard_upstream_of(double x, double grain_radius) {
  std::size_t drop = 0;
  // Keep at least the newest sphere, the generator's neighbour.
  while (drop + 1 < spheres_.size() && spheres_[drop].x + max_radius_ + grain_radius < x) ++drop;
  if (drop == 0) return;
  spheres_.erase(spheres_.begin(), spheres_.begin() + static_cast<std::ptrdiff_t>(drop));
  // What is left is complete for grain centres at or downstream of x only.
  discarded_up_to_ = std::max(discarded_up_to_, x);
}

double Section::complete_from(double grain_radius) const {
  if (parameters_.start == SectionStart::Paper && parameters_.model == BedModel::Kharlamov) {
    return std::max(-std::numeric_limits<double>::infinity(), discarded_up_to_);
  }
  // Spheres upstream of the first built would lie at x < first.x with a
  // radius of at most max_radius_: they could reach only grain centres
  // below first.x + max_radius_ + grain_radius.
  return std::max(first_x_ + max_radius_ + grain_radius, discarded_up_to_);
}

}  // namespace saltbed
