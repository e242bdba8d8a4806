#include "explorer/explorer_state.hpp"

#include <algorithm>

#include "saltbed/error.hpp"
#include "saltbed/render/diameter_transform.hpp"

namespace saltbed::explorer {

namespace {
// Warnings kept for the panel: the recent ones tell what went wrong.
constexpr std::size_t kMaxWarnings = 50;
}  // namespace

void ExplorerState::warn(std::string message) {
  warnings.push_back(std::move(message));
  if (warnings.size() > kMaxWarnings) warnings.erase(warnings.begin());
}

void ExplorerState::faster() { speed = std::min(kMaxSpeed, 2.0 * speed); }
void ExplorerState::slower() { speed = std::max(kMinSpeed, 0.5 * speed); }

void ExplorerState::fit_current_hop(const render::Rect& page) {
  const Session& s = *session;
  const HopTrack& hop = s.history().hops[s.current_hop()];
  const render::DiameterTransform in_d(s.scene().particle.diameter);  // the view is in D
  double x_lo = in_d.length(hop.record.x_start), x_hi = x_lo, y_hi = 1.5;
  for (const PathSample& p : hop.path) {
    const render::Point q = in_d.point(hop.record.x_start + p.x, p.y);
    x_lo = std::min(x_lo, q.x);
    x_hi = std::max(x_hi, q.x);
    y_hi = std::max(y_hi, q.y);
  }
  const double y_lo = -2.0;  // D: the bed's lowest centroids and the l bracket
  const double margin = 2.0;  // D around the hop
  const double scale = std::min(page.width() / (x_hi - x_lo + 2 * margin),
                                page.height() / (y_hi + 1.0 - y_lo));
  camera.pixels_per_diameter = std::clamp(scale, kMinPixelsPerDiameter, kMaxPixelsPerDiameter);
  camera.centre_x = 0.5 * (x_lo + x_hi);
  camera.centre_y = 0.5 * (y_lo + y_hi + 1.0);
}

std::string_view panel_name(Panel panel) {
  switch (panel) {
    case Panel::Collision: return "collision";
    case Panel::Scene: return "scene";
    case Panel::Numerics: return "numerics";
    case Panel::History: return "history";
    case Panel::Help: return "help";
  }
  return "collision";
}

Panel panel_named(std::string_view name) {
  std::string names;
  for (Panel panel : kPanels) {
    if (name == panel_name(panel)) return panel;
    names += (names.empty() ? "" : ", ") + std::string(panel_name(panel));
  }
  throw InputError("unknown panel '" + std::string(name) + "'; expected one of " + names);
}

}  // namespace saltbed::explorer
