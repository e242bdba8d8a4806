// Hops of trajectory 0 of the scene over its bed: the first descent from
// the start state (hop 0) and the saltation hops after it, the path of the
// grain centre sampled on each integrator step's dense output, the bed
// spheres of the local sections the grain met (paper section 2, Fig. 2),
// the impacts (eqs. 3, 4) and the apex of each hop.
//
// Hops are 10 to 20 D long and a few D high: one strip at equal scales
// would be a few points tall. The path is cut at the impact nearest its
// middle into two strips one above the other, both at the same equal
// scale, overlapping by a few D so that the cut is visible in both.
//
// A section forgets the spheres far behind the grain (saltation.hpp), so
// the snapshots of the impacts miss the start of the first section. Each
// section is rebuilt from its own stream (seed, SectionDraws, trajectory,
// k) as documented in saltation.hpp: the same spheres, bit for bit, which
// the union by x then merges with the snapshots.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <span>
#include <string>
#include <vector>

#include "saltbed/forces/flight_model.hpp"
#include "saltbed/render/diameter_transform.hpp"
#include "saltbed/render/figures.hpp"
#include "saltbed/render/glyphs.hpp"
#include "saltbed/section/section.hpp"
#include "saltbed/trajectory/saltation.hpp"

namespace saltbed::render {

namespace {

constexpr std::uint64_t kLastHop = 6;  // hops 0..6: seven hops stay readable on a page width
constexpr int kSamplesPerStep = 8;

struct HopPath {
  std::vector<double> times;
  std::vector<Point> points;  // m
  Point apex{0.0, -1e300};    // m
  bool ended = false;         // by an impact or another outcome
};

// Collects the sampled path of every hop, the impacts and the union of the
// spheres of every section snapshot (keyed by x: a sphere appears in every
// snapshot that still holds it, always with the same values).
class Collector final : public SaltationObserver {
 public:
  void on_step(std::uint64_t, const StepPath& step) override {
    if (hops.empty() || hops.back().ended) hops.emplace_back();
    HopPath& hop = hops.back();
    const double t0 = step.step().t0;
    const double t1 = step.step().t1;
    for (int k = hop.points.empty() ? 0 : 1; k <= kSamplesPerStep; ++k) {
      const double t = t0 + (t1 - t0) * k / kSamplesPerStep;
      const Eigen::Vector2d p = step.position(t);
      hop.times.push_back(t);
      hop.points.push_back({p.x(), p.y()});
    }
    double when = t0;
    const double top = step.highest_y(&when);
    if (top > hop.apex.y) {
      const Eigen::Vector2d p = step.position(when);
      hop.apex = {p.x(), top};
    }
  }
  void on_impact(const ImpactRecord& impact) override {
    if (hops.empty()) return;
    // The last step runs past the impact: cut the path at the contact.
    HopPath& hop = hops.back();
    const CollisionRecord& c = impact.collision;
    while (!hop.times.empty() && hop.times.back() > c.time) {
      hop.times.pop_back();
      hop.points.pop_back();
    }
    hop.times.push_back(c.time);
    hop.points.push_back({c.before.position.x(), c.before.position.y()});
    impacts.push_back(impact);
    for (const Sphere& s : c.section.spheres) spheres.emplace(s.x, s);
  }
  void on_hop(const HopRecord&) override {
    if (!hops.empty()) hops.back().ended = true;
  }
  bool wants_sections() const override { return true; }

  std::vector<HopPath> hops;
  std::vector<ImpactRecord> impacts;
  std::map<double, Sphere> spheres;
};

// The spheres the snapshots forgot: each section rebuilt from its stream
// up to the furthest impact on it.
void add_section_spheres(const SaltationSetup& setup, std::uint64_t seed, Collector& collector) {
  std::vector<std::pair<double, double>> sections;  // anchor, furthest impact x
  for (const ImpactRecord& impact : collector.impacts) {
    const SectionSnapshot& snapshot = impact.collision.section;
    const double x = impact.collision.before.position.x();
    if (sections.empty() || sections.back().first != snapshot.anchor_x) {
      sections.emplace_back(snapshot.anchor_x, x);
    } else {
      sections.back().second = std::max(sections.back().second, x);
    }
  }
  for (std::size_t k = 0; k < sections.size(); ++k) {
    Section section(setup.section(), sections[k].first, seed, 0, k);
    section.extend_to(sections[k].second, setup.grain().radius);
    for (const Sphere& s : section.spheres()) collector.spheres.emplace(s.x, s);
  }
}

// The strokes and fills the legend names, shared with the drawing.
struct TrajectoryStyles {
  Stroke mean_level{palette::kSection, 0.8, {4.0, 3.0}};
  Stroke outline{palette::kBed, 0.6, {}};
  Stroke struck_outline{palette::kContact, 0.8, {}};
  Color struck_fill = palette::kContact.with_alpha(0.45);
  Stroke path{palette::kPath, 1.1, {}};
  Stroke grain_outline{palette::kGrain, 0.8, {}};
  Color grain_fill = palette::kGrain.with_alpha(0.3);
};

// One of the two strips the trajectory is cut into (D).
struct Strip {
  double x0, x1, y0, y1;
};

// A strip's drawing: the mean level, the bed within 2 D of it, the spheres
// struck, the paths, the grain at each impact, the contact points and the
// apexes with the hop numbers.
void draw_strip_contents(Canvas& canvas, const Strip& strip, const DiameterTransform& in_d,
                         std::span<const Sphere> bed, const Collector& collector,
                         double grain_radius, const TrajectoryStyles& styles) {
  TextStyle hop_label;
  hop_label.size = 7.5;
  hop_label.align = Align::Middle;
  hop_label.baseline = Baseline::Bottom;
  canvas.line({strip.x0, 0.0}, {strip.x1, 0.0}, styles.mean_level);
  // The bed spheres within 2 D of the strip.
  draw_bed(canvas, in_d, bed,
           {{styles.outline, palette::kBedFill}, {}, strip.x0 - 2.0, strip.x1 + 2.0});
  // The spheres struck, then the path over them, the grain at each
  // impact touching the sphere it struck, the contact points.
  for (const ImpactRecord& impact : collector.impacts) {
    draw_sphere(canvas, in_d, impact.collision.bed, {styles.struck_outline, styles.struck_fill});
  }
  for (const HopPath& hop : collector.hops) draw_path(canvas, in_d, hop.points, styles.path);
  for (const ImpactRecord& impact : collector.impacts) {
    draw_grain(canvas, in_d, impact.collision.before.position, grain_radius,
               {styles.grain_outline, styles.grain_fill});
  }
  for (const ImpactRecord& impact : collector.impacts) {
    const Point c = in_d.point(impact.collision.impact.geometry.contact_point);
    canvas.marker(c, 3.5, palette::kContact);
    canvas.marker(c, 1.4, palette::kInk);
  }
  // The apex of each hop, with the hop's number above it.
  for (std::size_t k = 0; k < collector.hops.size(); ++k) {
    const Point apex = in_d.point(collector.hops[k].apex.x, collector.hops[k].apex.y);
    canvas.marker(apex, 4.0, palette::kHighlight);
    canvas.label(apex, std::to_string(k), hop_label, 0.0, -3.5);
  }
}

void draw_trajectory_legend(Canvas& canvas, double left, double right, double legend_top,
                            const TrajectoryStyles& styles) {
  // The legend in two boxes under the lower strip's axis title. The apex
  // entry gets a marker drawn over an invisible line sample (draw_legend
  // draws lines and squares only; its rows are font + 4 pt apart).
  const double legend_font = 8.0;
  draw_legend(canvas, {left, legend_top},
              {{"path of the grain centre", styles.path, {}, false},
               {"bed spheres of its sections", styles.outline, palette::kBedFill, true},
               {"mean level of centroids, y = 0", styles.mean_level, {}, false}},
              legend_font);
  const double second = left + 0.5 * (canvas.width() - left - right);
  draw_legend(canvas, {second, legend_top},
              {{"grain at an impact", styles.grain_outline, styles.grain_fill, true},
               {"sphere struck, \u2022 contact point", styles.struck_outline, styles.struck_fill,
                true},
               {"apex of a hop, with the hop's number", {palette::kInk.with_alpha(0.0), 0.1, {}},
                {}, false}},
              legend_font);
  const double row_height = legend_font + 4.0;
  canvas.page_ellipse({second + 5.0 + 8.0, legend_top + 3.0 + 2.5 * row_height}, 2.0, 2.0, nullptr,
                      &palette::kHighlight);
}

}  // namespace

// Long but linear: the run, then the figure drawn top to bottom (its parts
// are the functions above).
void draw_trajectory(Canvas& canvas, const FigureContext& context) {
  Scene scene = context.scene;
  scene.seed = context.seed;
  scene.run.hops = kLastHop;  // the trajectory stops after hop kLastHop
  const SaltationSetup setup(scene);
  const FlightModel model(setup.flight());
  Collector collector;
  std::string failure;
  try {
    simulate_trajectory(setup, model, 0, collector);
  } catch (const std::exception& e) {
    failure = e.what();  // drawn as far as it went, the reason written
  }
  const double D = scene.particle.diameter;
  const DiameterTransform in_d(D);  // the figure is drawn in D
  const double rr = in_d.length(setup.grain().radius);

  char text[200];
  std::snprintf(text, sizeof text,
                "Hops 0\u2013%zu of trajectory 0 over its bed (%s scene, seed %llu)",
                collector.hops.empty() ? std::size_t{0} : collector.hops.size() - 1,
                scene.name.c_str(), static_cast<unsigned long long>(context.seed));
  draw_title(canvas, text);
  if (collector.hops.empty()) return;

  add_section_spheres(setup, scene.seed, collector);

  // The path's extent (D) and the cut at the impact nearest its middle.
  double x_lo = 1e300, x_hi = -1e300;
  for (const HopPath& hop : collector.hops) {
    for (const Point& p : hop.points) {
      x_lo = std::min(x_lo, in_d.length(p.x));
      x_hi = std::max(x_hi, in_d.length(p.x));
    }
  }
  double cut = 0.5 * (x_lo + x_hi);
  double best = 1e300;
  for (const ImpactRecord& impact : collector.impacts) {
    const double x = in_d.length(impact.collision.before.position.x());
    if (std::abs(x - 0.5 * (x_lo + x_hi)) < best) {
      best = std::abs(x - 0.5 * (x_lo + x_hi));
      cut = x;
    }
  }
  constexpr double kMargin = 2.0;  // D beyond the path and beyond the cut
  const double width = std::max(cut - x_lo, x_hi - cut) + 2.0 * kMargin;
  Strip strips[2] = {{x_lo - kMargin, x_lo - kMargin + width, -1.5, 0.0},
                     {x_hi + kMargin - width, x_hi + kMargin, -1.5, 0.0}};
  for (Strip& strip : strips) {
    double top = 1.5;  // at least the bed
    for (const HopPath& hop : collector.hops) {
      for (const Point& p : hop.points) {
        const Point q = in_d.point(p.x, p.y);
        if (q.x >= strip.x0 && q.x <= strip.x1) top = std::max(top, q.y);
      }
    }
    strip.y1 = top + rr + 0.9;  // room for the hop numbers over the apexes
  }
  // One scale for both strips: the widest that fits the page's width and,
  // with the gaps for tick labels and the legend, its height.
  const double left = 40.0, right = 12.0, top_margin = 26.0, gap = 20.0, bottom = 84.0;
  const double heights = (strips[0].y1 - strips[0].y0) + (strips[1].y1 - strips[1].y0);
  const double scale = std::min((canvas.width() - left - right) / width,
                                (canvas.height() - top_margin - gap - bottom) / heights);

  const TrajectoryStyles styles;
  std::vector<Sphere> bed;
  bed.reserve(collector.spheres.size());
  for (const auto& [x, s] : collector.spheres) bed.push_back(s);
  double page_y = top_margin;
  Rect last_page;
  for (int row = 0; row < 2; ++row) {
    const Strip& strip = strips[row];
    const Rect area{left, page_y, left + scale * (strip.x1 - strip.x0),
                    page_y + scale * (strip.y1 - strip.y0)};
    page_y = area.y1 + gap;
    canvas.set_transform(Transform({strip.x0, strip.y0, strip.x1, strip.y1}, area, true));
    canvas.push_clip(area);
    draw_strip_contents(canvas, strip, in_d, bed, collector, setup.grain().radius, styles);
    canvas.pop_clip();
    draw_axes(canvas, {row == 1 ? "x / D" : "", 10, false}, {"y / D", 5, false});
    last_page = area;
    if (row == 0) {
      TextStyle note;
      note.size = 8.0;
      note.align = Align::End;
      note.baseline = Baseline::Top;
      std::snprintf(text, sizeof text, "equal scales; D = %.2f mm, u* = %.4f m/s", D * 1e3,
                    model.shear_velocity());
      canvas.page_text({area.x1 - 4.0, area.y0 + 4.0}, text, note);
      if (!failure.empty()) {
        note.color = palette::kGrain;
        canvas.page_text({area.x1 - 4.0, area.y0 + 15.0}, "stopped: " + failure, note);
      }
    }
  }

  draw_trajectory_legend(canvas, left, right, last_page.y1 + 32.0, styles);
}

}  // namespace saltbed::render
