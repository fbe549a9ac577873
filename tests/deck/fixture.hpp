#pragma once
// Inline bridges for the deck tests: a rectangular deck whose net frame is rotated and moved,
// with straight lanes along it, as traffic/ would produce from a SUMO net.

#include "core/bridge.hpp"

#include <cmath>
#include <string>

namespace shm::deck::test {

/// A length x breadth deck, deck frame at net (1000, 2000) rotated 30 deg, with `lanes` lanes of
/// 3.5 m on one edge "e" centred across the deck; the deck area is the full rectangle.
inline core::BridgeGeometry rectangleDeck(double length, double breadth, int lanes = 2) {
  core::BridgeGeometry g;
  g.frame.origin = core::Vec2(1000, 2000);
  g.frame.angle = M_PI / 6;
  g.length = length;
  g.breadth = breadth;
  g.area = {{core::Vec2(0, 0), core::Vec2(length, 0), core::Vec2(length, breadth), core::Vec2(0, breadth)}};
  const double y0 = 0.5 * breadth - 0.5 * 3.5 * (lanes - 1);
  for (int i = 0; i < lanes; ++i) {
    // SUMO lane 0 is the rightmost, i.e. the lowest y for travel along +x.
    const double y = y0 + 3.5 * i;
    g.lanes.push_back({"e_" + std::to_string(i), "e",
                       {g.frame.toParent(core::Vec2(0, y)), g.frame.toParent(core::Vec2(length, y))}, 3.5});
  }
  return g;
}

}  // namespace shm::deck::test
