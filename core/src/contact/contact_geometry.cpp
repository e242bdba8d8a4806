#include "saltbed/contact/contact_geometry.hpp"

#include <cmath>

#include "saltbed/contact/collision_angle.hpp"

namespace saltbed {

ContactGeometry contact_geometry(const Eigen::Vector2d& grain, double grain_radius,
                                 const Sphere& bed) {
  ContactGeometry geometry;
  const double dx = grain.x() - bed.x;
  const double dy = grain.y() - bed.y;
  const double distance = std::hypot(dx, dy);
  geometry.alpha = collision_angle({dx, dy});
  geometry.normal = distance > 0.0
                        ? Eigen::Vector2d(dx / distance, dy / distance)
                        : Eigen::Vector2d(-std::sin(geometry.alpha), std::cos(geometry.alpha));
  const Eigen::Vector2d& n = geometry.normal;
  geometry.tangent = Eigen::Vector2d(n.y() + 0.0, -n.x() + 0.0);
  geometry.contact_point = grain - grain_radius * n;
  return geometry;
}

}  // namespace saltbed
