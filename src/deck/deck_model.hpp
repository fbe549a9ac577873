#pragma once
// The fixed deck of an episode: frame and area from the bridge geometry, the survey grid, which
// cells have deck area, and the base the UAV starts from. Built once; never changes after.

#include "config/deck.hpp"
#include "config/limits.hpp"
#include "core/bridge.hpp"
#include "core/raster.hpp"

#include <vector>

namespace shm::deck {

/// A grid cell: col along deck x, row along deck y.
struct Cell {
  int col = 0;
  int row = 0;
  bool operator==(const Cell&) const = default;
};

struct Grid {
  double cell_m = 100.0;  ///< cell side, m
  int cols = 0;           ///< cells along deck x
  int rows = 0;           ///< cells along deck y

  int count() const { return cols * rows; }
  int index(const Cell& c) const { return c.row * cols + c.col; }
  Cell cell(int index) const { return {index % cols, index / cols}; }
  bool inside(const Cell& c) const { return c.col >= 0 && c.row >= 0 && c.col < cols && c.row < rows; }
  /// Centre of a cell, deck coordinates, m.
  core::Vec2 centre(const Cell& c) const { return {(c.col + 0.5) * cell_m, (c.row + 0.5) * cell_m}; }
  /// Cell holding a deck point (may be outside the grid for points off the deck).
  Cell cellOf(const core::Vec2& p) const;
};

struct DeckModel {
  core::BridgeGeometry geometry;  ///< lanes (net coords), net -> deck frame, extent, area pieces
  Grid grid;
  core::Mask mask;                ///< 1 where the deck has area, at the coverage resolution
  std::vector<int> deck_pixels;   ///< per cell (grid index): mask pixels of deck area in it
  std::vector<char> surveyable;   ///< per cell: has deck area, so the survey must cover it
  Cell base;                      ///< where the UAV starts: the surveyable cell nearest deck corner (0, 0)

  double length() const { return geometry.length; }
  double breadth() const { return geometry.breadth; }
  int surveyableCount() const;
  /// True when `p` (deck coordinates) lies on the deck area.
  bool onDeck(const core::Vec2& p) const;
};

/// The survey grid over `geometry`: square cells of deck.cell_size_m, or of the camera footprint
/// `footprint_m` when that is 0, from the deck origin over [0, length] x [0, breadth]. Throws
/// core::Error("deck", ...) naming the keys when it would exceed limits.max_grid_cells.
Grid surveyGrid(const core::BridgeGeometry& geometry, const config::DeckConfig& deck, double footprint_m,
                const config::LimitsConfig& limits = {});
/// The same with the footprint of the configured camera (makeCamera): what the env flies, also
/// when camera.fov_deg sets the footprint instead of uav.scan_range_m.
Grid surveyGrid(const core::BridgeGeometry& geometry, const config::DeckConfig& deck, const config::UavConfig& uav,
                const config::CameraConfig& camera, const config::LimitsConfig& limits);

/// Builds the deck model on surveyGrid (paper: 100 m cells, 8 x 6 on the 800 x 600 m deck).
/// `deck` follows its config rules (config::validate) and `footprint_m` > 0. Throws
/// core::Error("deck", ...) for a geometry without extent or area, or a grid or coverage raster
/// over `limits` (limits.max_grid_cells, limits.max_raster_mb).
DeckModel buildDeckModel(const core::BridgeGeometry& geometry, const config::DeckConfig& deck, double footprint_m,
                         const config::LimitsConfig& limits = {});

}  // namespace shm::deck
