#include "core/bridge.hpp"

#include "core/number_text.hpp"
#include "core/size_limit.hpp"


namespace shm::core {

namespace {

// The small slack keeps an exact multiple (800 m at 0.5 m) from growing a column.
constexpr double kSlack = 1e-9;

}  // namespace

Mask deckAreaMask(const BridgeGeometry& g, double resolution) {
  Mask m(int(countAlong(g.length, resolution, kSlack)), int(countAlong(g.breadth, resolution, kSlack)), resolution);
  for (const Polygon& piece : g.area) fillPolygon(m, piece, 1);
  return m;
}

void requireDeckRaster(const BridgeGeometry& g, double resolution, double bytes_per_px, double max_mb,
                       const std::string& where, const std::string& what, const std::string& key) {
  const std::string by = key + " = " + significant(resolution, 6) + " m on the " + significant(g.length, 6) + " x " +
                         significant(g.breadth, 6) + " m deck";
  requireWithin({where, what, by, countAlong(g.length, resolution, kSlack), countAlong(g.breadth, resolution, kSlack),
                 bytes_per_px, max_mb, "limits.max_raster_mb"});
}

}  // namespace shm::core
