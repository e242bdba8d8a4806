#include "explorer/camera.hpp"

#include <algorithm>

namespace saltbed::explorer {

render::Rect Camera::world(const render::Rect& page) const {
  const double half_w = 0.5 * page.width() / pixels_per_diameter;
  const double half_h = 0.5 * page.height() / pixels_per_diameter;
  return {centre_x - half_w, centre_y - half_h, centre_x + half_w, centre_y + half_h};
}

render::Transform Camera::transform(const render::Rect& page) const {
  return render::Transform(world(page), page, true);
}

render::Point Camera::to_world(const render::Rect& page, render::Point p) const {
  const render::Rect w = world(page);
  return {w.x0 + (p.x - page.x0) / pixels_per_diameter,
          w.y1 - (p.y - page.y0) / pixels_per_diameter};
}

void Camera::zoom_at(const render::Rect& page, render::Point page_point, double factor) {
  const render::Point before = to_world(page, page_point);
  pixels_per_diameter =
      std::clamp(pixels_per_diameter * factor, kMinPixelsPerDiameter, kMaxPixelsPerDiameter);
  const render::Point after = to_world(page, page_point);
  centre_x += before.x - after.x;
  centre_y += before.y - after.y;
}

void Camera::pan(double dx_pixels, double dy_pixels) {
  centre_x -= dx_pixels / pixels_per_diameter;
  centre_y += dy_pixels / pixels_per_diameter;
}

void Camera::keep_in_view(const render::Rect& page, double x, double y) {
  // The grain stays within the middle half of the page width; the view
  // moves only when it leaves it, so that the bed does not slide under a
  // grain that rattles in place.
  const render::Rect w = world(page);
  const double margin = 0.25 * w.width();
  if (x < w.x0 + margin) centre_x -= (w.x0 + margin) - x;
  if (x > w.x1 - margin) centre_x += x - (w.x1 - margin);
  const double margin_y = 0.2 * w.height();
  if (y > w.y1 - margin_y) centre_y += y - (w.y1 - margin_y);
  if (y < w.y0 + margin_y) centre_y -= (w.y0 + margin_y) - y;
}

}  // namespace saltbed::explorer
