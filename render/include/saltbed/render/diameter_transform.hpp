#pragma once
// Metres to grain diameters: the unit every figure and the explorer draw
// lengths in.
//
// The engine works in SI units; a drawing of a bed, a grain or a contact
// reads best in grain diameters D (the paper's figures are drawn so, and a
// scene's D sets the scale). The glyphs (glyphs.hpp, contact_frame.hpp)
// take metres and convert here, so that no figure writes its own `/ D`.
//
// A coordinate is divided by D, not multiplied by a stored 1/D: the two
// differ in the last bit, and the golden images were drawn by division.
// Fig. 6, drawn in units of the mean bed diameter, passes that instead.

#include <Eigen/Core>

#include "saltbed/render/canvas.hpp"
#include "saltbed/sphere.hpp"

namespace saltbed::render {

class DiameterTransform {
 public:
  explicit DiameterTransform(double diameter) : diameter_(diameter) {}

  double diameter() const { return diameter_; }  // D (m)
  // A length (m) in D.
  double length(double metres) const { return metres / diameter_; }
  // A point (m) in D.
  Point point(double x, double y) const { return {x / diameter_, y / diameter_}; }
  Point point(const Eigen::Vector2d& metres) const { return point(metres.x(), metres.y()); }
  // A sphere's centre in D.
  Point centre(const Sphere& sphere) const { return point(sphere.x, sphere.y); }

 private:
  double diameter_;
};

}  // namespace saltbed::render
