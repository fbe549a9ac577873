#include "traffic/occupancy.hpp"

#include "core/error.hpp"

#include <cmath>

namespace shm::traffic {

Occupancy::Occupancy(const core::BridgeGeometry& deck, double resolution_m)
    : deck_(core::deckAreaMask(deck, resolution_m)), occupied_(deck_.width, deck_.height, resolution_m),
      deckPixels_(core::countSet(deck_)) {}

Occupancy checkedOccupancy(const core::BridgeGeometry& deck, double resolution_m, double max_raster_mb,
                           const std::string& where) {
  core::requireDeckRaster(deck, resolution_m, sizeof(std::uint8_t), max_raster_mb, where, "occupancy raster",
                          "traffic.occupancy_resolution_m");
  return Occupancy(deck, resolution_m);
}

void Occupancy::update(const std::vector<Footprint>& footprints) {
  for (std::uint32_t i : set_) occupied_.data[i] = 0;
  set_.clear();
  covered_ = 0;
  for (const auto& f : footprints) {
    const auto c = f.box.corners();
    core::forEachPixelIn(core::Polygon(c.begin(), c.end()), occupied_.width, occupied_.height,
                         occupied_.resolution, [&](int r, int col) {
                           const std::uint32_t i = std::uint32_t(r) * std::uint32_t(occupied_.width) + std::uint32_t(col);
                           if (occupied_.data[i]) return;  // overlapping vehicles count once
                           occupied_.data[i] = 1;
                           set_.push_back(i);
                           covered_ += deck_.data[i] != 0;
                         });
  }
  vehicles_ = footprints.size();
}

double Occupancy::fraction() const { return deckPixels_ ? double(covered_) / double(deckPixels_) : 0.0; }

std::vector<std::uint8_t> Occupancy::cells(double cell_m, int cols, int rows) const {
  if (!(cell_m > 0.0) || cols <= 0 || rows <= 0) throw core::Error("traffic", "grid cells need a size > 0 and cols, rows > 0");
  std::vector<std::uint8_t> out(size_t(cols) * size_t(rows), 0);
  for (std::uint32_t i : set_) {
    if (!deck_.data[i]) continue;
    const int r = int(i / std::uint32_t(occupied_.width)), c = int(i % std::uint32_t(occupied_.width));
    const core::Vec2 p = occupied_.centre(r, c);
    const int cc = int(std::floor(p.x() / cell_m)), cr = int(std::floor(p.y() / cell_m));
    if (cc >= 0 && cr >= 0 && cc < cols && cr < rows) out[size_t(cr) * size_t(cols) + size_t(cc)] = 1;
  }
  return out;
}

void TrafficStats::add(const Occupancy& occ) {
  ++n_;
  vehicles_ += double(occ.vehicles());
  occupancy_ += occ.fraction();
}

}  // namespace shm::traffic
