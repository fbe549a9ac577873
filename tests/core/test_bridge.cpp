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

TEST_CASE("a deck raster over its limit is refused before it is allocated", "[core]") {
  BridgeGeometry g;
  g.length = 800.0;
  g.breadth = 600.0;
  g.area = {{Vec2(0, 0), Vec2(800, 0), Vec2(800, 600), Vec2(0, 600)}};
  CHECK_NOTHROW(requireDeckRaster(g, 0.5, 1.0, 64.0, "deck", "coverage raster", "deck.coverage_resolution_m"));
  // 1e-6 m: 8e8 x 6e8 pixels, 4.8e17 bytes.
  CHECK_THROWS_WITH(requireDeckRaster(g, 1e-6, 1.0, 64.0, "deck", "coverage raster", "deck.coverage_resolution_m"),
                    Catch::Contains("deck: deck.coverage_resolution_m = 1e-06 m on the 800 x 600 m deck give a coverage "
                                    "raster of 800000000 x 600000000 (4.8e+11 MB), over limits.max_raster_mb = 64"));
  // Sides past an int are refused whatever the limit: rasters index them with int.
  CHECK_THROWS_WITH(requireDeckRaster(g, 1e-7, 0.0, 1e300, "deck", "raster", "r"), Catch::Contains("along a side"));
}
