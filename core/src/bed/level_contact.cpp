#include "saltbed/bed/level_contact.hpp"

#include <algorithm>
#include <cmath>

#include "saltbed/contact/collision_angle.hpp"

namespace saltbed {

LevelContact straight_path_contact(double theta, double b, double contact_distance) {
  // The path: direction u = (cos theta, -sin theta), its normal on the upper
  // side p = (sin theta, cos theta). The first touch is at b p - s u with
  // s = sqrt(R^2 - b^2) still to go to the point nearest the centre.
  const double R = contact_distance;
  const Eigen::Vector2d u(std::cos(theta), -std::sin(theta));
  const Eigen::Vector2d p(std::sin(theta), std::cos(theta));
  const double s = std::sqrt(std::max(0.0, R * R - b * b));
  LevelContact contact;
  contact.offset = b * p - s * u;
  contact.alpha = collision_angle(contact.offset);
  return contact;
}

}  // namespace saltbed
