#include "core/bridge.hpp"

#include <algorithm>
#include <cmath>

namespace shm::core {

Mask deckAreaMask(const BridgeGeometry& g, double resolution) {
  // The small epsilon keeps an exact multiple (800 m at 0.5 m) from growing a column.
  Mask m(std::max(1, int(std::ceil(g.length / resolution - 1e-9))), std::max(1, int(std::ceil(g.breadth / resolution - 1e-9))),
         resolution);
  for (const Polygon& piece : g.area) fillPolygon(m, piece, 1);
  return m;
}

}  // namespace shm::core
