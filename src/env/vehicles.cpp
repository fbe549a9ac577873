#include "env/vehicles.hpp"

#include <cmath>

namespace shm::env {

bool mayOverlap(const core::OrientedBox& box, const core::OrientedBox& view) {
  const double r = 0.5 * std::hypot(box.length, box.width);
  const double hx = 0.5 * std::abs(view.length * std::cos(view.heading)) + 0.5 * std::abs(view.width * std::sin(view.heading));
  const double hy = 0.5 * std::abs(view.length * std::sin(view.heading)) + 0.5 * std::abs(view.width * std::cos(view.heading));
  const core::Vec2 d = box.center - view.center;
  return std::abs(d.x()) <= hx + r && std::abs(d.y()) <= hy + r;
}

void vehiclesInView(const std::vector<traffic::Footprint>& footprints, const core::OrientedBox& view,
                    std::vector<deck::VehicleView>& out) {
  out.clear();
  for (const traffic::Footprint& f : footprints)
    if (mayOverlap(f.box, view)) out.push_back({f.box, deck::vehicleKind(f.type), deck::bodyGreyFor(f.id)});
}

}  // namespace shm::env
