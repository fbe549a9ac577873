#pragma once
// The bridge as read from a SUMO net: lane shapes in net coordinates, and the deck frame that
// follows the bridge's principal axis. Produced by traffic/ (from the net), consumed by deck/
// (mask, grid, lane markings) and env/. Plain data, no behaviour.

#include "core/geometry.hpp"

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

}  // namespace shm::core
