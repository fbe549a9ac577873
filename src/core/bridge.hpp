#pragma once
// The bridge as read from a SUMO net: lane shapes in net coordinates, and the deck frame that
// follows the bridge's principal axis. Produced by traffic/ (from the net), consumed by deck/
// (mask, grid, lane markings) and env/.

#include "core/geometry.hpp"
#include "core/raster.hpp"

#include <string>
#include <vector>

namespace shm::core {

struct LaneShape {
  std::string id;      ///< SUMO lane id
  std::string edge;    ///< SUMO edge id
  Polyline shape;      ///< centre line, net coordinates, m
  double width = 3.2;  ///< m
};

struct BridgeGeometry {
  std::vector<LaneShape> lanes;      ///< the bridge edges' lanes, net coordinates
  Frame2 frame;                      ///< net -> deck; deck x runs along the principal axis
  double length = 0.0;               ///< deck extent along x, m; deck occupies [0, length] x [0, breadth]
  double breadth = 0.0;              ///< deck extent along y, m
  std::vector<Polygon> area;         ///< deck area pieces in deck coordinates (lanes + shoulder), union = deck
};

/// Raster over [0, length] x [0, breadth] at `resolution` m per pixel (> 0), 1 where a pixel's
/// centre lies in the deck area: the deck mask shared by occupancy, coverage and the texture.
/// Check its size with requireDeckRaster first when the resolution comes from a setting.
Mask deckAreaMask(const BridgeGeometry& geometry, double resolution);

/// Throws core::Error(where, ...) when a raster of deckAreaMask's shape at `resolution`, of
/// `bytes_per_px` bytes a pixel, would exceed `max_mb` (limits.max_raster_mb); the message names
/// `what` the raster is and `key`, the setting that gave the resolution.
void requireDeckRaster(const BridgeGeometry& geometry, double resolution, double bytes_per_px, double max_mb,
                       const std::string& where, const std::string& what, const std::string& key);

}  // namespace shm::core
