#include "saltbed/trajectory_stepper.hpp"

#include <algorithm>
#include <cmath>
#include <span>
#include <string>
#include <utility>

#include "saltbed/contact.hpp"
#include "saltbed/error.hpp"
#include "saltbed/random_stream.hpp"

namespace saltbed {

namespace {

bool finite(const FlightState& s) {
  return s.position.allFinite() && s.velocity.allFinite() && std::isfinite(s.omega);
}

bool same_bits(const FlightState& a, const FlightState& b) {
  return a.position == b.position && a.velocity == b.velocity && a.omega == b.omega;
}

// The spheres of `section` whose centres lie in [lo, hi], as a span.
std::span<const Sphere> spheres_between(const Section& section, double lo, double hi) {
  const std::vector<Sphere>& all = section.spheres();
  const auto by_x = [](const Sphere& s, double x) { return s.x < x; };
  const auto first = std::lower_bound(all.begin(), all.end(), lo, by_x);
  const auto last = std::lower_bound(first, all.end(), hi, by_x);
  return {all.data() + (first - all.begin()), static_cast<std::size_t>(last - first)};
}

// The paper's contact test (eq. 3 at the end of the step): the deepest
// overlap with a sphere the grain is moving into.
std::optional<Contact> overlap_at_end(const StepPath& step, double r,
                                      std::span<const Sphere> spheres) {
  const Eigen::Vector2d x = step.step().end.position;
  const Eigen::Vector2d v = step.step().end.velocity;
  std::optional<Contact> deepest;
  for (std::size_t i = 0; i < spheres.size(); ++i) {
    const Eigen::Vector2d offset = x - Eigen::Vector2d(spheres[i].x, spheres[i].y);
    const double depth = r + spheres[i].r - offset.norm();
    if (depth <= 0.0 || offset.dot(v) >= 0.0) continue;
    if (deepest && deepest->overlap_at_start >= depth) continue;
    Contact c;
    c.time = step.step().t1;
    c.sphere = i;
    c.position = x;
    c.geometry = contact_geometry(x, r, spheres[i]);
    c.overlap_at_start = depth;
    deepest = c;
  }
  return deepest;
}

// Counts the force evaluations a piece of work makes, as the difference of
// the model's counter, so that other steppers sharing the model in between
// (the explorer's cursor and frontier) do not disturb a hop's count.
class EvaluationMeter {
 public:
  EvaluationMeter(const FlightModel& model, std::uint64_t& total)
      : model_(model), total_(total), before_(model.evaluations()) {}
  ~EvaluationMeter() { total_ += model_.evaluations() - before_; }
  EvaluationMeter(const EvaluationMeter&) = delete;
  EvaluationMeter& operator=(const EvaluationMeter&) = delete;

 private:
  const FlightModel& model_;
  std::uint64_t& total_;
  std::uint64_t before_;
};

}  // namespace

TrajectoryStepper::TrajectoryStepper(const SaltationSetup& setup, const FlightModel& model,
                                     std::uint64_t index)
    : setup_(&setup), model_(&model), index_(index) {
  const Scene& scene = setup.scene();
  integrator_ = make_integrator(scene.numerics, model, scene.particle.diameter,
                                model.shear_velocity());
  history_ = model.make_basset_history();
  state_.position = Eigen::Vector2d(0.0, scene.run.start.height);
  state_.velocity = scene.run.start.velocity;
  state_.omega = scene.run.start.omega;
  start_hop(0);
  EvaluationMeter meter(model, hop_.evaluations);
  if (history_) history_->reset(t_, model.fluid_velocity(state_.position) - state_.velocity);
  rate_ = model.rate(t_, state_, history_.get());
}

TrajectoryStepper::TrajectoryStepper(const TrajectoryStepper& other)
    : setup_(other.setup_),
      model_(other.model_),
      index_(other.index_),
      integrator_(other.integrator_->clone()),
      history_(other.history_ ? std::make_unique<BassetHistory>(*other.history_) : nullptr),
      t_(other.t_),
      state_(other.state_),
      rate_(other.rate_),
      section_(other.section_),
      last_step_(other.last_step_),
      sections_built_(other.sections_built_),
      short_hops_(other.short_hops_),
      hop_(other.hop_),
      result_(other.result_),
      finished_(other.finished_) {}

TrajectoryStepper& TrajectoryStepper::operator=(const TrajectoryStepper& other) {
  if (this != &other) {
    TrajectoryStepper copy(other);
    *this = std::move(copy);
  }
  return *this;
}

TrajectoryStepper::~TrajectoryStepper() = default;

void TrajectoryStepper::start_hop(std::uint64_t number) {
  hop_ = HopRecord{};
  hop_.trajectory = index_;
  hop_.hop = number;
  hop_.t_start = t_;
  hop_.x_start = state_.position.x();
  hop_.apex_y = state_.position.y();
  last_step_.reset();
}

StepEvent TrajectoryStepper::finish(HopOutcome outcome, std::string message,
                                    SaltationObserver& observer) {
  hop_.outcome = outcome;
  hop_.x_end = state_.position.x();
  hop_.duration = t_ - hop_.t_start;
  result_.steps += hop_.steps;
  result_.evaluations += hop_.evaluations;
  observer.on_hop(hop_);
  ++result_.hops;
  result_.final_outcome = outcome;
  result_.message = std::move(message);
  finished_ = true;
  return StepEvent::End;
}

void TrajectoryStepper::rebind(const SaltationSetup& setup, const FlightModel& model) {
  if (hop_.steps != 0) {
    throw InputError("a trajectory can change its scene only at the start of a hop");
  }
  setup_ = &setup;
  model_ = &model;
  const Scene& scene = setup.scene();
  integrator_ = make_integrator(scene.numerics, model, scene.particle.diameter,
                                model.shear_velocity());
  // The history force restarts: its memory of the earlier hops belongs to
  // the old scene's fluid.
  history_ = model.make_basset_history();
  EvaluationMeter meter(model, hop_.evaluations);
  if (history_) history_->reset(t_, model.fluid_velocity(state_.position) - state_.velocity);
  rate_ = model.rate(t_, state_, history_.get());
}

StepEvent TrajectoryStepper::advance(SaltationObserver& observer) {
  if (finished_) return StepEvent::End;
  const Scene& scene = setup_->scene();
  const SaltationLimits& limits = setup_->limits();
  const FlightModel& model = *model_;
  const double diameter = scene.particle.diameter;
  const double r = 0.5 * diameter;
  // Centre height of the trigger; for the level models, of the impact level
  // (their trigger height is model_reachable_top, bed_model.hpp).
  const double level = setup_->trigger_height() + r;
  const double r_max = setup_->section().bed.max_radius();
  const double max_height = limits.max_height_ratio * diameter;
  // Below every sphere's bottom (the mirror of the highest top) a grain
  // centre has passed through the bed: a contact was stepped over.
  const double floor = -reachable_top_height(scene.bed) - r;
  const double max_speed =
      limits.max_speed_ratio * std::max(model.shear_velocity(), model.settling_velocity());

  if (hop_.steps >= scene.numerics.max_steps_per_hop) {
    return finish(HopOutcome::StepLimit,
                  "hop " + std::to_string(hop_.hop) + " needed more than " +
                      std::to_string(scene.numerics.max_steps_per_hop) +
                      " steps (numerics.max_steps_per_hop)",
                  observer);
  }
  const double elapsed = t_ - hop_.t_start;
  if (elapsed >= scene.numerics.max_hop_duration) {
    return finish(HopOutcome::Suspended,
                  "hop " + std::to_string(hop_.hop) + " stayed in flight for " +
                      std::to_string(scene.numerics.max_hop_duration) +
                      " s (numerics.max_hop_duration): the grain is suspended",
                  observer);
  }
  const bool level_model = !has_bed_spheres(scene.bed_model.model);
  if (level_model && hop_.steps == 0 && hop_.hop > 0 && state_.velocity.y() <= 0.0) {
    // A rebound that still descends: no bed geometry stops it, so the grain
    // collides again at once, with a new draw (a hop of zero length; the
    // short-hop rule of SaltationLimits brings a grain that keeps doing
    // this to rest).
    GrainState before{state_.position, state_.velocity, state_.omega};
    try {
      return complete_impact(level_collision(t_, before), state_.position, 0.0, observer);
    } catch (const LimitError& e) {
      return finish(HopOutcome::StepLimit, e.what(), observer);
    }
  }
  FlightStep raw;
  try {
    EvaluationMeter meter(model, hop_.evaluations);
    raw = integrator_->advance(t_, state_, rate_, scene.numerics.max_hop_duration - elapsed,
                               history_.get());
  } catch (const LimitError& e) {
    return finish(HopOutcome::StepLimit, e.what(), observer);
  }
  ++hop_.steps;
  if (!finite(raw.end) || !raw.end_rate.acceleration.allFinite()) {
    return finish(HopOutcome::Invalid,
                  "the state stopped being finite at t = " + std::to_string(raw.t1) +
                      " s in hop " + std::to_string(hop_.hop),
                  observer);
  }
  if (raw.end.velocity.norm() > max_speed) {
    return finish(HopOutcome::Invalid,
                  "the grain's speed exceeded " + std::to_string(max_speed) +
                      " m/s (max_speed_ratio x max(u*, w_s)) at t = " + std::to_string(raw.t1) +
                      " s in hop " + std::to_string(hop_.hop) +
                      ": the integration is unstable; use a smaller step or the "
                      "exponential_euler integrator",
                  observer);
  }
  if (raw.end.position.y() < floor) {
    return finish(HopOutcome::Invalid,
                  "the grain passed through the bed in hop " + std::to_string(hop_.hop) +
                      " (its centre fell below every sphere): a contact was stepped over; use "
                      "located contacts or a smaller step",
                  observer);
  }
  last_step_.emplace(raw);
  const StepPath& step = *last_step_;
  // The apex so far; if the step ends in an impact, only its part before
  // the contact counts (set below).
  const double apex_before_step = hop_.apex_y;
  double top_time = raw.t0;
  const double step_top = step.highest_y(&top_time);
  hop_.apex_y = std::max(hop_.apex_y, step_top);
  if (hop_.apex_y > max_height) {
    return finish(HopOutcome::Invalid,
                  "the grain rose above " + std::to_string(max_height) +
                      " m (max_height_ratio D), outside the model's flow",
                  observer);
  }
  observer.on_step(index_, step);
  // A grain that strikes the bed while still rising has its apex at the
  // contact, not where the step's path would have gone after it.
  const auto cut_apex_at = [&](double contact_time) {
    if (top_time > contact_time) {
      hop_.apex_y = std::max(
          {apex_before_step, step.position(raw.t0).y(), step.position(contact_time).y()});
    }
  };

  if (level_model) {
    // After an impact the grain starts at the level, rising: only a later
    // descent through it is the next impact.
    double from = raw.t0;
    if (step.position(raw.t0).y() <= level) from = std::max(from, top_time);
    const std::optional<double> hit = first_time_at_or_below(step, level, from, raw.t1);
    if (hit && step.velocity(*hit).y() < 0.0) {
      GrainState before{step.position(*hit), step.velocity(*hit), step.omega(*hit)};
      cut_apex_at(*hit);
      CollisionRecord collision;
      try {
        collision = level_collision(*hit, before);
      } catch (const LimitError& e) {
        return finish(HopOutcome::StepLimit, e.what(), observer);
      }
      return complete_impact(std::move(collision), before.position, 0.0, observer);
    }
    t_ = raw.t1;
    state_ = raw.end;
    rate_ = raw.end_rate;
    if (history_) history_->commit(t_, model.fluid_velocity(state_.position) - state_.velocity);
    return StepEvent::Flight;
  }

  // The section: built when the grain descends into reach of the bed.
  double search_from = raw.t0;
  if (!section_) {
    const std::optional<double> trigger = first_time_at_or_below(step, level, raw.t0, raw.t1);
    if (trigger && step.velocity(*trigger).y() < 0.0) {
      section_.emplace(setup_->section(), step.position(*trigger).x(), scene.seed, index_,
                       sections_built_++);
      search_from = *trigger;
    }
  }

  std::optional<Contact> contact;
  std::span<const Sphere> near;
  if (section_) {
    const auto [x_lo, x_hi] = step.x_range(search_from, raw.t1);
    try {
      section_->extend_to(x_hi, r);
    } catch (const LimitError& e) {
      return finish(HopOutcome::StepLimit, e.what(), observer);
    }
    section_->discard_upstream_of(x_lo - limits.memory_behind_ratio * diameter, r);
    if (x_lo < section_->complete_from(r)) {
      return finish(HopOutcome::Invalid,
                    "the grain flew upstream out of its bed section in hop " +
                        std::to_string(hop_.hop),
                    observer);
    }
    near = spheres_between(*section_, x_lo - r - r_max, x_hi + r + r_max);
    if (scene.numerics.contact == ContactDetection::Located) {
      contact = first_contact(step, r, near, search_from, raw.t1);
    } else {
      contact = overlap_at_end(step, r, near);
    }
  }

  if (contact) {
    CollisionRecord collision;
    collision.time = contact->time;
    collision.bed_sphere =
        static_cast<std::size_t>(&near[contact->sphere] - section_->spheres().data());
    collision.bed = near[contact->sphere];
    collision.before.position = step.position(contact->time);
    collision.before.velocity = step.velocity(contact->time);
    collision.before.omega = step.omega(contact->time);
    collision.overlap_at_trigger = contact->overlap_at_start;
    GrainState touching = collision.before;
    touching.position += contact->overlap_at_start * contact->geometry.normal;
    const double v_n = touching.velocity.dot(contact->geometry.normal);
    if (v_n < 0.0) {
      collision.impact = resolve_impact(touching, setup_->grain(), collision.bed, scene.collision);
      if (observer.wants_sections()) {
        collision.section = {section_->parameters().start, section_->anchor_x(),
                             section_->start_segment(), section_->spheres()};
      }
      cut_apex_at(contact->time);
      return complete_impact(std::move(collision), touching.position, contact->overlap_at_start,
                             observer);
    }
    // Touching without approaching (a graze): no impulse; fly on.
  }

  t_ = raw.t1;
  state_ = raw.end;
  rate_ = raw.end_rate;
  if (history_) history_->commit(t_, model.fluid_velocity(state_.position) - state_.velocity);
  // Out of reach of every sphere: the next descent meets a new section.
  if (section_ && state_.position.y() > level) section_.reset();
  return StepEvent::Flight;
}

StepEvent TrajectoryStepper::complete_impact(CollisionRecord collision,
                                             const Eigen::Vector2d& touching, double penetration,
                                             SaltationObserver& observer) {
  const Scene& scene = setup_->scene();
  const SaltationLimits& limits = setup_->limits();
  const double diameter = scene.particle.diameter;
  const Eigen::Vector2d collision_position = collision.before.position;
  const Eigen::Vector2d velocity_before = collision.before.velocity;
  t_ = collision.time;
  state_.position = touching;
  state_.velocity = collision.impact.velocity_after;
  state_.omega = collision.impact.omega_after;
  hop_.x_end = touching.x();
  hop_.duration = t_ - hop_.t_start;
  const bool short_hop = std::abs(hop_.x_end - hop_.x_start) < limits.short_hop_ratio * diameter;
  short_hops_ = short_hop ? short_hops_ + 1 : 0;
  const bool at_rest = state_.velocity.norm() < setup_->rest_speed() ||
                       short_hops_ >= limits.short_hops_for_rest;
  hop_.outcome = at_rest ? HopOutcome::Rest : HopOutcome::Impact;
  ImpactRecord impact{index_, hop_.hop, std::move(collision), penetration};
  observer.on_impact(impact);
  observer.on_hop(hop_);
  ++result_.hops;
  result_.steps += hop_.steps;
  result_.evaluations += hop_.evaluations;
  if (at_rest) {
    result_.final_outcome = HopOutcome::Rest;
    result_.message = "the grain came to rest after hop " + std::to_string(hop_.hop);
    finished_ = true;
    return StepEvent::End;
  }
  if (hop_.hop >= scene.run.hops) {
    finished_ = true;
    return StepEvent::End;
  }
  // The next hop starts at the impact.
  start_hop(hop_.hop + 1);
  const FlightModel& model = *model_;
  EvaluationMeter meter(model, hop_.evaluations);
  if (history_) {
    // The flight up to the impact, then the jump of u_r at it: both
    // parts of the history force (Lukerchenko et al. 2012).
    history_->commit(t_, model.fluid_velocity(collision_position) - velocity_before);
    history_->jump(t_, model.fluid_velocity(state_.position) - state_.velocity);
  }
  integrator_->restart();
  rate_ = model.rate(t_, state_, history_.get());
  return StepEvent::Impact;
}

CollisionRecord TrajectoryStepper::level_collision(double t, const GrainState& before) const {
  const Scene& scene = setup_->scene();
  const BedModelParameters& m = scene.bed_model;
  const GrainProperties& grain = setup_->grain();
  const double r = grain.radius;
  CollisionRecord collision;
  collision.trigger_time = t;
  collision.time = t;
  collision.before = before;
  if (m.model == BedModel::LeeHsu) {
    // No impact law: the take-off is fixed (Lee & Hsu 1994), without spin.
    const GrainInertia inertia = grain_inertia(grain, scene.collision);
    const Eigen::Vector2d v = lee_hsu_takeoff(m, model_->shear_velocity());
    ImpactResult& result = collision.impact;
    result.normal = {0.0, 1.0};
    result.tangent = {1.0, 0.0};
    result.contact_point = before.position - Eigen::Vector2d(0.0, r);
    result.v_n_before = before.velocity.y();
    result.v_tau_before = before.velocity.x();
    result.v_tau_contact_before = before.velocity.x() + r * before.omega;
    result.velocity_after = v;
    result.omega_after = 0.0;
    result.v_n_after = v.y();
    result.v_tau_after = v.x();
    result.v_tau_contact_after = v.x();
    result.energy_before = kinetic_energy(inertia, before.velocity, before.omega);
    result.energy_after = kinetic_energy(inertia, v, 0.0);
    result.inertia = inertia;
    collision.bed = {before.position.x(), before.position.y() - r, 0.0};
    collision.has_geometry = false;
    return collision;
  }
  // The incidence below the horizontal, mirrored for a grain moving
  // upstream so that the geometry is always that of a downstream descent.
  const bool upstream = before.velocity.x() < 0.0;
  const double theta = std::atan2(-before.velocity.y(), std::abs(before.velocity.x()));
  RandomStream stream(scene.seed, StreamPurpose::LevelContacts, index_, hop_.hop);
  const BedParameters& bed = scene.bed;
  // A draw whose contact the grain does not approach (a graze to rounding,
  // zeta within 1e-16 of 1) is drawn again; kMaxLevelDraws bounds it, and a
  // radius r_b <= 0 (z < -1/sigma_r) is drawn again like the paper's beds.
  constexpr int kMaxLevelDraws = 1000;
  for (int attempt = 0; attempt < kMaxLevelDraws; ++attempt) {
    LevelContact contact;
    double bed_radius = bed.mean_radius();
    if (m.model == BedModel::NinoGarcia) {
      contact = nino_garcia_contact(theta, stream.next_uniform(), r + bed.mean_radius(),
                                    m.neighbour_spacing_ratio * bed.mean_diameter);
    } else {
      const double z = stream.next_normal();
      const double zeta = stream.next_uniform();
      if (!(bed.mean_radius() + bed.radius_sd() * z > 0.0)) continue;
      const DrawnContact drawn = loukertchenko_contact(
          theta, z, zeta, r, bed, m.placement_segment_ratio * bed.mean_diameter);
      contact = drawn.contact;
      bed_radius = drawn.bed_radius;
    }
    if (upstream) contact.offset.x() = -contact.offset.x();
    const Eigen::Vector2d centre = before.position - contact.offset;
    collision.bed = {centre.x(), centre.y(), bed_radius};
    if (before.velocity.dot(contact.offset) >= 0.0) continue;
    collision.impact = resolve_impact(before, grain, collision.bed, scene.collision);
    return collision;
  }
  throw LimitError("the " + std::string(bed_model_name(m.model)) + " model drew " +
                   std::to_string(kMaxLevelDraws) +
                   " collisions in a row that the grain does not approach");
}

bool TrajectoryStepper::same_state(const TrajectoryStepper& other) const {
  const auto same_rate = [](const FlightRate& a, const FlightRate& b) {
    return a.velocity == b.velocity && a.acceleration == b.acceleration &&
           a.spin_rate == b.spin_rate;
  };
  const auto same_section = [](const std::optional<Section>& a, const std::optional<Section>& b) {
    if (a.has_value() != b.has_value()) return false;
    if (!a) return true;
    if (a->anchor_x() != b->anchor_x() || a->spheres().size() != b->spheres().size()) {
      return false;
    }
    for (std::size_t i = 0; i < a->spheres().size(); ++i) {
      const Sphere& p = a->spheres()[i];
      const Sphere& q = b->spheres()[i];
      if (p.x != q.x || p.y != q.y || p.r != q.r) return false;
    }
    return true;
  };
  const bool same_history =
      (history_ == nullptr) == (other.history_ == nullptr) &&
      (history_ == nullptr || history_->same_state(*other.history_));
  return setup_ == other.setup_ && model_ == other.model_ && index_ == other.index_ &&
         t_ == other.t_ && same_bits(state_, other.state_) && same_rate(rate_, other.rate_) &&
         same_section(section_, other.section_) && sections_built_ == other.sections_built_ &&
         short_hops_ == other.short_hops_ && hop_.hop == other.hop_.hop &&
         hop_.steps == other.hop_.steps && hop_.apex_y == other.hop_.apex_y &&
         finished_ == other.finished_ &&
         integrator_->next_step() == other.integrator_->next_step() && same_history;
}

FlownHop fly_hop(const TrajectoryStepper& take_off, const SaltationSetup& setup,
                 const FlightModel& model) {
  TrajectoryStepper stepper = take_off;
  stepper.rebind(setup, model);
  // The first hop reported is this one; its impact comes just before it.
  struct FirstHop final : SaltationObserver {
    std::optional<HopRecord> hop;
    std::optional<ImpactRecord> impact;
    void on_impact(const ImpactRecord& i) override {
      if (!hop) impact = i;
    }
    void on_hop(const HopRecord& h) override {
      if (!hop) hop = h;
    }
  } first;
  while (!first.hop && stepper.advance(first) != StepEvent::End) {
  }
  return {first.hop.value_or(stepper.hop()), first.hop ? first.impact : std::nullopt};
}

}  // namespace saltbed
