#include <catch2/catch.hpp>

#include "core/bridge.hpp"

using namespace shm::core;

TEST_CASE("deck area mask covers exactly the deck pieces", "[core]") {
  BridgeGeometry g;
  g.length = 20.0;
  g.breadth = 10.0;
  g.area = {{Vec2(0, 0), Vec2(20, 0), Vec2(20, 4), Vec2(0, 4)}, {Vec2(0, 6), Vec2(20, 6), Vec2(20, 10), Vec2(0, 10)}};
  const Mask m = deckAreaMask(g, 1.0);
  CHECK(m.width == 20);
  CHECK(m.height == 10);
  CHECK(countSet(m) == 160);  // two 20 x 4 strips; the gap between them is not deck
  CHECK(m.at(4, 5) == 0);
  CHECK(m.at(6, 5) == 1);
  CHECK(deckAreaMask(g, 0.5).width == 40);  // an exact multiple adds no column
}
