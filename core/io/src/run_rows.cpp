#include "saltbed/io/run_rows.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string_view>
#include <vector>

#include "saltbed/ensemble/clustered_mean.hpp"
#include "saltbed/ensemble/running_stats.hpp"
#include "saltbed/error.hpp"
#include "saltbed/io/output_file.hpp"
#include "saltbed/support/angle_histogram.hpp"

namespace saltbed::io {

const char* const kHopsHeader =
    "trajectory,hop,x_start,x_end,length,apex_y,duration,mean_velocity,outcome,steps,evaluations,"
    "reason";
const char* const kCollisionsHeader =
    "trajectory,hop,time,x,y,bed_x,bed_y,bed_r,alpha,contact_x,contact_y,normal_x,normal_y,"
    "vx_before,vy_before,omega_before,vx_after,vy_after,omega_after,v_n_before,v_tau_before,"
    "v_tau_contact_before,mode,normal_impulse,tangential_impulse,energy_before,energy_after,"
    "penetration,stokes_number,restitution,reynolds_number";

namespace {

// Columns of hops.csv that the summary reads.
constexpr int kHopColumns = 12;
constexpr int kHopTrajectory = 0, kHopIndex = 1, kHopLength = 4, kHopApex = 5, kHopDuration = 6, kHopVelocity = 7,
              kHopOutcome = 8, kHopEvaluations = 10, kHopReason = 11;
// Columns of collisions.csv that the summary reads.
constexpr int kCollisionColumns = 31;
constexpr int kCollisionTrajectory = 0, kCollisionAlpha = 8, kCollisionVxAfter = 16, kCollisionVyAfter = 17,
              kCollisionMode = 22, kCollisionReynolds = 30;


std::string n(double value) { return format_number(value); }

// One CSV row, built in a buffer and written to the stream at once: a row
// costs one stream call instead of one per field (the hop's output was a
// fifth of a run's time). Numbers are std::to_chars' shortest text, the
// bytes of format_number().
class RowText {
 public:
  RowText() { text_.reserve(512); }
  RowText& operator<<(double value) {
    std::array<char, 32> buffer{};
    const auto [end, error] = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
    if (error != std::errc{}) return *this << std::string_view("?");
    text_.append(buffer.data(), end);
    return *this;
  }
  RowText& operator<<(std::uint64_t value) {
    std::array<char, 24> buffer{};
    const auto end = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value).ptr;
    text_.append(buffer.data(), end);
    return *this;
  }
  RowText& operator<<(std::string_view text) {
    text_.append(text);
    return *this;
  }
  RowText& operator<<(char c) {
    text_.push_back(c);
    return *this;
  }
  void write_to(std::ostream& out) const {
    out.write(text_.data(), static_cast<std::streamsize>(text_.size()));
  }

 private:
  std::string text_;
};

std::vector<std::string_view> split(std::string_view line) {
  std::vector<std::string_view> fields;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = line.find(',', start);
    fields.push_back(line.substr(start, comma - start));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return fields;
}

// A field read back from a CSV file: where it is, for the messages. The
// files are saltbed's own, but merge reads them from shard folders, where
// they are input like any other.
struct FieldPlace {
  const std::filesystem::path& file;
  std::uint64_t line;
  std::string_view column;  // its header's name
  std::string where() const {
    return file.string() + ":" + std::to_string(line) + ": " + std::string(column);
  }
};

double number(std::string_view field, const FieldPlace& place) {
  double value = 0.0;
  const auto [end, error] = std::from_chars(field.data(), field.data() + field.size(), value);
  if (error != std::errc{} || end != field.data() + field.size()) {
    throw InputError(place.where() + ": not a number: '" + std::string(field) + "'");
  }
  return value;
}

// A trajectory index or a count, parsed as the integer it was written as:
// read as a double and converted, a value outside std::uint64_t's range
// (-1, 1e300) would be undefined behaviour, not merely a wrong number.
std::uint64_t whole_number(std::string_view field, const FieldPlace& place) {
  std::uint64_t value = 0;
  const auto [end, error] = std::from_chars(field.data(), field.data() + field.size(), value);
  if (error != std::errc{} || end != field.data() + field.size()) {
    throw InputError(place.where() + ": must be a whole number in [0, 2^64), got '" +
                     std::string(field) + "'");
  }
  return value;
}

// Calls row(fields, number_of, whole_of) for every data row of a CSV file
// with `columns` columns (the header is skipped); number_of(k) reads field
// k as a number and whole_of(k) as a whole number >= 0, naming the file,
// line and column if it is not one.
template <typename Row>
void for_each_row(const std::filesystem::path& file, std::size_t columns, Row&& row) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot read " + file.string());
  std::string header;
  std::getline(in, header);
  const std::vector<std::string_view> names = split(header);
  std::string line;
  std::uint64_t line_number = 1;
  while (std::getline(in, line)) {
    ++line_number;
    const auto fields = split(line);
    if (fields.size() != columns) {
      throw InputError(file.string() + ":" + std::to_string(line_number) + ": expected " +
                       std::to_string(columns) + " columns");
    }
    const auto place = [&](int k) {
      const auto column = static_cast<std::size_t>(k);
      return FieldPlace{file, line_number,
                        column < names.size() ? names[column] : std::string_view("?")};
    };
    const auto field = [&](int k) { return fields[static_cast<std::size_t>(k)]; };
    row(fields, [&](int k) { return number(field(k), place(k)); },
        [&](int k) { return whole_number(field(k), place(k)); });
  }
}

nlohmann::json stats_json(const RunningStats& s, double scale) {
  return {{"count", s.count()},
          {"mean", s.mean()},
          {"sd", s.stddev()},
          {"stderr", s.standard_error()},
          {"mean_scaled", s.mean() / scale},
          {"sd_scaled", s.stddev() / scale},
          {"stderr_scaled", s.standard_error() / scale}};
}

// The same, with the standard error that allows for the correlation of the
// values of one trajectory (clustered_mean.hpp): "stderr" treats them as
// independent, "stderr_by_trajectory" does not.
nlohmann::json stats_json(const RunningStats& s, const ClusteredMean& by_trajectory,
                          double scale) {
  nlohmann::json j = stats_json(s, scale);
  j["trajectories"] = by_trajectory.clusters();
  j["stderr_by_trajectory"] = by_trajectory.standard_error();
  j["stderr_by_trajectory_scaled"] = by_trajectory.standard_error() / scale;
  return j;
}

// The impacts' particle Reynolds numbers: their statistics and the largest.
nlohmann::json reynolds_json(const RunningStats& s) {
  nlohmann::json j = stats_json(s, 1.0);
  j["max"] = s.count() > 0 ? s.max() : 0.0;
  return j;
}

// One quantity's two accumulators.
struct Quantity {
  RunningStats stats;
  ClusteredMean by_trajectory;
  void add(std::uint64_t trajectory, double value) {
    stats.add(value);
    by_trajectory.add(trajectory, value);
  }
  nlohmann::json json(double scale) const { return stats_json(stats, by_trajectory, scale); }
};

}  // namespace

void write_hop_row(std::ostream& out, const HopRecord& hop) {
  RowText row;
  row << hop.trajectory << ',' << hop.hop << ',' << hop.x_start << ',' << hop.x_end << ','
      << hop.length() << ',' << hop.apex_y << ',' << hop.duration << ','
      << hop.mean_velocity() << ',' << hop_outcome_name(hop.outcome) << ',' << hop.steps << ','
      << hop.evaluations << ',' << hop.reason << '\n';
  row.write_to(out);
}

void write_collision_row(std::ostream& out, const ImpactRecord& record) {
  const CollisionRecord& c = record.collision;
  const ImpactResult& i = c.impact;
  RowText row;
  row << record.trajectory << ',' << record.hop << ',' << c.time << ',' << c.before.position.x()
      << ',' << c.before.position.y() << ',';
  if (c.has_geometry()) {
    row << c.bed.x << ',' << c.bed.y << ',' << c.bed.r << ',' << i.geometry.alpha << ','
        << i.geometry.contact_point.x() << ',' << i.geometry.contact_point.y() << ','
        << i.geometry.normal.x() << ',' << i.geometry.normal.y() << ',';
  } else {
    // No contact geometry (Lee & Hsu): the eight geometry columns are empty.
    row << std::string_view(",,,,,,,,");
  }
  row << c.before.velocity.x() << ',' << c.before.velocity.y() << ',' << c.before.omega << ','
      << i.velocity_after.x() << ',' << i.velocity_after.y() << ',' << i.omega_after << ','
      << i.v_n_before << ',' << i.v_tau_before << ',' << i.v_tau_contact_before << ','
      << impact_mode_name(i.mode) << ',' << i.normal_impulse << ',' << i.tangential_impulse << ','
      << i.energy_before << ',' << i.energy_after << ',' << record.penetration << ','
      << i.stokes_number << ',' << i.restitution << ',' << record.reynolds_number << '\n';
  row.write_to(out);
}

nlohmann::json summarize_hops(const std::filesystem::path& hops_csv, double diameter,
                              double shear_velocity) {
  Quantity length, apex, duration, velocity;
  RunningStats evaluations;
  std::array<std::uint64_t, kHopOutcomeCount> outcomes{};
  std::map<std::string, std::uint64_t> reasons;  // sorted: the same order in every run
  std::uint64_t rows = 0;
  for_each_row(hops_csv, kHopColumns, [&](const auto& f, auto number_of, auto whole_of) {
    ++rows;
    int outcome = -1;
    for (int k = 0; k < kHopOutcomeCount; ++k) {
      if (f[kHopOutcome] == hop_outcome_name(static_cast<HopOutcome>(k))) outcome = k;
    }
    if (outcome < 0) throw std::runtime_error(hops_csv.string() + ": unknown outcome");
    ++outcomes[outcome];
    if (!f[kHopReason].empty()) ++reasons[std::string(f[kHopReason])];
    // Hop 0 is the first descent from the start state, not a saltation
    // hop; hops that did not end in an impact have no length.
    if (number_of(kHopIndex) < 1.0 || outcome != static_cast<int>(HopOutcome::Impact)) return;
    const std::uint64_t trajectory = whole_of(kHopTrajectory);
    length.add(trajectory, number_of(kHopLength));
    apex.add(trajectory, number_of(kHopApex));
    duration.add(trajectory, number_of(kHopDuration));
    velocity.add(trajectory, number_of(kHopVelocity));
    evaluations.add(number_of(kHopEvaluations));
  });
  nlohmann::json outcome_counts = nlohmann::json::object();
  for (int k = 0; k < kHopOutcomeCount; ++k) {
    outcome_counts[std::string(hop_outcome_name(static_cast<HopOutcome>(k)))] = outcomes[k];
  }
  const double time_scale = diameter / shear_velocity;
  return {{"hop_rows", rows},
          {"scales",
           {{"diameter", diameter}, {"shear_velocity", shear_velocity}, {"time", time_scale}}},
          {"hops",
           {{"count", length.stats.count()},
            {"length", length.json(diameter)},
            {"apex_height", apex.json(diameter)},
            {"duration", duration.json(time_scale)},
            {"velocity", velocity.json(shear_velocity)},
            {"evaluations", stats_json(evaluations, 1.0)}}},
          {"outcomes", outcome_counts},
          {"reasons", reasons}};
}

nlohmann::json summarize_collisions(const std::filesystem::path& collisions_csv,
                                    std::optional<double> shear_velocity) {
  Quantity alpha;
  RunningStats rebound_vx, rebound_vy, reynolds;
  AngleHistogram alpha_histogram;
  std::uint64_t stick = 0, slip = 0, takeoff = 0;
  for_each_row(collisions_csv, kCollisionColumns, [&](const auto& f, auto number_of, auto whole_of) {
    rebound_vx.add(number_of(kCollisionVxAfter));
    rebound_vy.add(number_of(kCollisionVyAfter));
    reynolds.add(number_of(kCollisionReynolds));
    // A fixed take-off (Lee & Hsu) has no collision angle and no mode.
    if (f[kCollisionMode] == impact_mode_name(ImpactMode::FixedTakeoff)) {
      ++takeoff;
      return;
    }
    const double a = number_of(kCollisionAlpha);
    alpha.add(whole_of(kCollisionTrajectory), a);
    alpha_histogram.add(a);
    (f[kCollisionMode] == impact_mode_name(ImpactMode::Stick) ? stick : slip) += 1;
  });
  const double impacts = static_cast<double>(stick + slip);
  // Scaled by u* where the run has a flow; the collision stage has none,
  // and its rebound velocities are given in m/s only.
  const auto rebound = [&](const RunningStats& s) {
    if (shear_velocity) return stats_json(s, *shear_velocity);
    nlohmann::json j = stats_json(s, 1.0);
    for (const char* scaled : {"mean_scaled", "sd_scaled", "stderr_scaled"}) j.erase(scaled);
    return j;
  };
  // A share of no impacts is undefined: null, not 0.
  const auto share = [&](std::uint64_t part) {
    return impacts > 0 ? nlohmann::json(static_cast<double>(part) / impacts) : nlohmann::json();
  };
  return {{"count", stick + slip + takeoff},
          {"fixed_takeoffs", takeoff},
          {"alpha", alpha.json(1.0)},
          {"alpha_histogram_degrees",
           {{"edges", alpha_histogram.edges_degrees}, {"counts", alpha_histogram.counts}}},
          {"rebound_vx", rebound(rebound_vx)},
          {"rebound_vy", rebound(rebound_vy)},
          {"reynolds_number", reynolds_json(reynolds)},
          {"stick_share", share(stick)},
          {"slip_share", share(slip)}};
}

const char* const kBedsHeader =
    "bed,spheres,l_over_d,radius_mean,radius_sd,elevation_mean,elevation_sd,draws,rejected,"
    "withdrawn";

void write_bed_row(std::ostream& out, std::uint64_t bed, const BedStatistics& stats,
                   double mean_diameter) {
  out << bed << ',' << stats.kept << ',' << n(stats.dx.mean() / mean_diameter) << ','
      << n(stats.radius.mean()) << ',' << n(stats.radius.stddev()) << ','
      << n(stats.elevation.mean()) << ',' << n(stats.elevation.stddev()) << ',' << stats.draws
      << ',' << stats.rejected_total() << ',' << stats.withdrawn << '\n';
}

nlohmann::json summarize_beds(const std::filesystem::path& beds_csv) {
  // l is estimated per bed (eq. 5); independent beds give its standard error.
  RunningStats l_over_d, radius, elevation_sd;
  std::uint64_t spheres = 0, draws = 0, rejected = 0, withdrawn = 0;
  for_each_row(beds_csv, 10, [&](const auto&, auto number_of, auto whole_of) {
    spheres += whole_of(1);
    l_over_d.add(number_of(2));
    radius.add(number_of(3));
    elevation_sd.add(number_of(6));
    draws += whole_of(7);
    rejected += whole_of(8);
    withdrawn += whole_of(9);
  });
  return {{"beds", l_over_d.count()},
          {"spheres", spheres},
          {"l_over_d", stats_json(l_over_d, 1.0)},
          {"radius_mean", stats_json(radius, 1.0)},
          {"elevation_sd", stats_json(elevation_sd, 1.0)},
          {"draws", draws},
          {"rejected", rejected},
          {"rejection_rate", draws > 0 ? static_cast<double>(rejected) / static_cast<double>(draws) : 0.0},
          {"withdrawn", withdrawn}};
}

}  // namespace saltbed::io
