#include "deck/deck_model.hpp"

#include "deck/camera.hpp"

#include "core/error.hpp"
#include "core/size_limit.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace shm::deck {

Cell Grid::cellOf(const core::Vec2& p) const {
  return {int(std::floor(p.x() / cell_m)), int(std::floor(p.y() / cell_m))};
}

int DeckModel::surveyableCount() const { return int(std::count(surveyable.begin(), surveyable.end(), 1)); }

bool DeckModel::onDeck(const core::Vec2& p) const {
  return std::any_of(geometry.area.begin(), geometry.area.end(), [&](const core::Polygon& a) { return core::contains(a, p); });
}

Grid surveyGrid(const core::BridgeGeometry& geometry, const config::DeckConfig& deck, double footprint_m,
                const config::LimitsConfig& limits) {
  const double cell = deck.cell_size_m > 0.0 ? deck.cell_size_m : footprint_m;
  // A deck a hair longer than whole cells (float noise from the net) gets no sliver column.
  const double cols = core::countAlong(geometry.length, cell, 1e-6), rows = core::countAlong(geometry.breadth, cell, 1e-6);
  std::ostringstream by;
  by.precision(6);
  by << (deck.cell_size_m > 0.0 ? "deck.cell_size_m" : "the camera footprint (uav.scan_range_m, or camera.fov_deg at uav.altitude_m)")
     << " = " << cell << " m on the " << geometry.length << " x " << geometry.breadth << " m deck";
  core::requireWithin({"deck", "survey grid", by.str(), cols, rows, 0.0, limits.max_grid_cells, "limits.max_grid_cells"});
  return {cell, int(cols), int(rows)};
}

Grid surveyGrid(const core::BridgeGeometry& geometry, const config::DeckConfig& deck, const config::UavConfig& uav,
                const config::CameraConfig& camera, const config::LimitsConfig& limits) {
  return surveyGrid(geometry, deck, makeCamera(uav, camera).footprint_m, limits);
}

DeckModel buildDeckModel(const core::BridgeGeometry& geometry, const config::DeckConfig& deck, double footprint_m,
                         const config::LimitsConfig& limits) {
  if (!(geometry.length > 0.0 && geometry.breadth > 0.0) || geometry.area.empty())
    throw core::Error("deck", "bridge geometry has no deck area (length " + std::to_string(geometry.length) +
                                  " m, breadth " + std::to_string(geometry.breadth) + " m)");

  DeckModel m;
  m.geometry = geometry;
  m.grid = surveyGrid(geometry, deck, footprint_m, limits);
  core::requireDeckRaster(geometry, deck.coverage_resolution_m, sizeof(std::uint8_t), limits.max_raster_mb, "deck",
                          "coverage raster", "deck.coverage_resolution_m");
  m.mask = core::deckAreaMask(geometry, deck.coverage_resolution_m);
  if (core::countSet(m.mask) == 0) throw core::Error("deck", "deck area covers no pixel at the coverage resolution");

  m.deck_pixels.assign(m.grid.count(), 0);
  for (int r = 0; r < m.mask.height; ++r)
    for (int c = 0; c < m.mask.width; ++c)
      if (m.mask.at(r, c)) {
        const Cell cl = m.grid.cellOf(m.mask.centre(r, c));
        if (m.grid.inside(cl)) ++m.deck_pixels[m.grid.index(cl)];
      }
  m.surveyable.resize(m.grid.count());
  for (int i = 0; i < m.grid.count(); ++i) m.surveyable[i] = m.deck_pixels[i] > 0;

  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i < m.grid.count(); ++i)
    if (m.surveyable[i]) {
      const double d = m.grid.centre(m.grid.cell(i)).norm();
      if (d < best) best = d, m.base = m.grid.cell(i);
    }
  return m;
}

}  // namespace shm::deck
