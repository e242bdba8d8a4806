// The glyphs (glyphs.hpp). Every coordinate is converted by the
// DiameterTransform and then drawn through the canvas's world transform,
// in the order the figures' golden images were drawn.

#include "saltbed/render/glyphs.hpp"

#include <cmath>
#include <vector>

namespace saltbed::render {

namespace {

void disc(Canvas& canvas, Point centre, double radius, const DiscStyle& style) {
  canvas.circle(centre, radius, &style.outline, style.fill ? &*style.fill : nullptr);
}

}  // namespace

void draw_bed(Canvas& canvas, const DiameterTransform& in_d, std::span<const Sphere> spheres,
              const BedStyle& style) {
  for (const Sphere& s : spheres) {
    const double x = in_d.length(s.x);
    if (x < style.x_min || x > style.x_max) continue;
    if (style.fill_of) {
      const Color fill = style.fill_of(s);
      canvas.circle(in_d.centre(s), in_d.length(s.r), &style.sphere.outline, &fill);
    } else {
      disc(canvas, in_d.centre(s), in_d.length(s.r), style.sphere);
    }
  }
}

void draw_sphere(Canvas& canvas, const DiameterTransform& in_d, const Sphere& sphere,
                 const DiscStyle& style) {
  disc(canvas, in_d.centre(sphere), in_d.length(sphere.r), style);
}

void draw_sphere_centres(Canvas& canvas, const DiameterTransform& in_d,
                         std::span<const Sphere> spheres, double size, const Color& color) {
  for (const Sphere& s : spheres) canvas.marker(in_d.centre(s), size, color);
}

void draw_grain(Canvas& canvas, const DiameterTransform& in_d, const Eigen::Vector2d& centre,
                double radius, const DiscStyle& style) {
  disc(canvas, in_d.point(centre), in_d.length(radius), style);
}

void draw_path(Canvas& canvas, const DiameterTransform& in_d, std::span<const Point> metres,
               const Stroke& stroke) {
  std::vector<Point> points;
  points.reserve(metres.size());
  for (const Point& p : metres) points.push_back(in_d.point(p.x, p.y));
  canvas.polyline(points, stroke);
}

void draw_spin(Canvas& canvas, const DiameterTransform& in_d, const Eigen::Vector2d& centre_m,
               double radius, double ring, double from, double to, std::string_view label,
               const SpinStyle& style) {
  const Point centre = in_d.point(centre_m);
  const double r = in_d.length(radius) + ring + style.gap;
  const auto at = [&](double angle) {
    return Point{centre.x + r * std::cos(angle), centre.y + r * std::sin(angle)};
  };
  Point first = at(from);
  if (style.segments > 0) {
    std::vector<Point> arc;
    for (int k = 0; k <= style.segments; ++k)
      arc.push_back(at(from + (to - from) * k / style.segments));
    canvas.polyline(arc, style.stroke);
    canvas.arrow(arc[static_cast<std::size_t>(style.segments - 1)],
                 arc[static_cast<std::size_t>(style.segments)], style.stroke, style.head);
    first = arc[0];
  } else {
    const double head = style.head_sweep * (to > from ? 1.0 : -1.0);  // rad under the head
    canvas.arc(centre, r, from, to - head, style.stroke);
    canvas.arrow(at(to - head), at(to), style.stroke, style.head);
  }
  if (label.empty()) return;
  TextStyle text = style.label;
  text.color = style.stroke.color;
  if (style.label_at == SpinStyle::LabelAt::Start) {
    canvas.label(first, label, text, style.label_offset.x, style.label_offset.y);
  } else {
    const double middle = 0.5 * (from + to);
    canvas.label(at(middle), label, text, style.label_gap * std::cos(middle),
                 -style.label_gap * std::sin(middle));
  }
}

}  // namespace saltbed::render
