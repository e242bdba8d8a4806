#pragma once
// The explorer's camera: which part of the world (in grain diameters D, x
// downstream, y up from the mean level of the bed's centroids) a page
// shows, at equal scales so that circles stay circles.

#include "saltbed/render/canvas.hpp"

namespace saltbed::explorer {

// Zoom bounds (pixels per D): below the smallest the bed is a grey band
// (spheres under half a pixel), above the largest one grain fills a screen.
inline constexpr double kMinPixelsPerDiameter = 0.5;
inline constexpr double kMaxPixelsPerDiameter = 2000.0;

struct Camera {
  double centre_x = 0.0;  // D
  double centre_y = 1.5;  // D: the bed and a hop's height in view
  double pixels_per_diameter = 40.0;
  bool follow = true;  // keep the grain in view as it moves

  // The world rectangle shown on `page` (pixels or points).
  render::Rect world(const render::Rect& page) const;
  render::Transform transform(const render::Rect& page) const;
  // Page point (pixels) to world (D).
  render::Point to_world(const render::Rect& page, render::Point page_point) const;
  // Zooms by `factor` keeping the world point under `page_point` fixed.
  void zoom_at(const render::Rect& page, render::Point page_point, double factor);
  // Pans by a page displacement (pixels; the world follows the mouse).
  void pan(double dx_pixels, double dy_pixels);
  // Follow mode: moves so that the grain at (x, y) (D) stays inside the
  // middle of the page, with the bed in view.
  void keep_in_view(const render::Rect& page, double x, double y);
};

}  // namespace saltbed::explorer
