#include "env/vehicles.hpp"

#include <algorithm>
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

bool onVehicle(const detect::Detection& d, const core::Mask& hidden, const core::Vec2& origin, double gsd) {
  const auto marked = [&](const core::Vec2& p) {
    const int c = int(std::floor((p.x() - origin.x()) / gsd)), r = int(std::floor((p.y() - origin.y()) / gsd));
    return hidden.inside(r, c) && hidden.at(r, c) != 0;
  };
  if (marked(d.region.center)) return true;
  if (d.axis.size() < 2) return false;
  // Points evenly spaced along the axis polyline, both ends included.
  constexpr int kSamples = 9;
  const double total = core::length(d.axis);
  int on = 0;
  size_t seg = 1;
  double done = 0.0;
  for (int k = 0; k < kSamples; ++k) {
    const double s = total * k / (kSamples - 1);
    while (seg + 1 < d.axis.size() && done + (d.axis[seg] - d.axis[seg - 1]).norm() < s) done += (d.axis[seg] - d.axis[seg - 1]).norm(), ++seg;
    const double len = (d.axis[seg] - d.axis[seg - 1]).norm();
    const double t = len > 0.0 ? std::clamp((s - done) / len, 0.0, 1.0) : 0.0;
    on += marked(d.axis[seg - 1] + t * (d.axis[seg] - d.axis[seg - 1]));
  }
  return 2 * on >= kSamples;
}

std::vector<std::uint8_t> standingCells(const std::vector<traffic::Footprint>& footprints, const deck::Grid& grid,
                                        double below_mps) {
  std::vector<std::uint8_t> out(size_t(grid.count()), 0);
  for (const traffic::Footprint& f : footprints) {
    if (f.speed_mps >= below_mps) continue;
    const deck::Cell c = grid.cellOf(f.box.center);
    if (grid.inside(c)) out[size_t(grid.index(c))] = 1;
  }
  return out;
}

}  // namespace shm::env
