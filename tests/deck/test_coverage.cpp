#include <catch2/catch.hpp>

#include "deck/coverage.hpp"
#include "fixture.hpp"

using namespace shm;
using namespace shm::deck;

namespace {

DeckModel threeByTwo() {
  config::DeckConfig cfg;
  cfg.cell_size_m = 20.0;
  cfg.coverage_resolution_m = 0.5;
  return buildDeckModel(test::rectangleDeck(60, 40), cfg, 20.0);  // 3 x 2 cells, 120 x 80 px
}

}  // namespace

TEST_CASE("coverage grows only by unoccluded deck pixels", "[deck]") {
  const DeckModel m = threeByTwo();
  Coverage cov(m);
  const core::OrientedBox view{core::Vec2(10, 10), 20, 20, 0};  // cell (0, 0) exactly
  const core::OrientedBox car{core::Vec2(10, 10), 4, 2, 0};      // 8 x 4 px
  CHECK(cov.observe(view, {car}) == 40 * 40 - 32);
  CHECK(cov.cellFraction({0, 0}) == Approx(1.0 - 32.0 / 1600));
  CHECK_FALSE(cov.cellComplete({0, 0}, 0.99, 100.0));
  CHECK(cov.cellComplete({0, 0}, 0.98, 100.0));
  CHECK(cov.cellFraction({1, 0}) == 0.0);
  // Same view and car again: nothing new. Car gone: exactly the pixels it hid.
  CHECK(cov.observe(view, {car}) == 0);
  CHECK(cov.observe(view, {}) == 32);
  CHECK(cov.cellFraction({0, 0}) == 1.0);
  // Every inspected pixel lies in a view and off every occluder at the time it was seen.
  const core::OrientedBox view2{core::Vec2(30, 20), 20, 20, 0};
  const core::OrientedBox bus{core::Vec2(30, 20), 12, 3, 0.5};
  core::Mask hidden(m.mask.width, m.mask.height, m.mask.resolution);
  core::fillBox(hidden, bus);
  const core::Mask before = cov.inspected();
  const size_t fresh = cov.observe(view2, {bus});
  size_t grown = 0;
  for (size_t i = 0; i < before.data.size(); ++i)
    if (cov.inspected().data[i] && !before.data[i]) {
      ++grown;
      CHECK_FALSE(hidden.data[i]);
    }
  CHECK(grown == fresh);
  CHECK(cov.inspectedPixels() == core::countSet(cov.inspected()));
}

TEST_CASE("a cleared coverage starts again from nothing inspected", "[deck]") {
  const DeckModel m = threeByTwo();
  Coverage cov(m);
  const core::OrientedBox view{core::Vec2(10, 10), 20, 20, 0};
  REQUIRE(cov.observe(view, {}) == 1600);
  cov.clear();
  CHECK(cov.inspectedPixels() == 0);
  CHECK(cov.fraction() == 0.0);
  CHECK(cov.cellFraction({0, 0}) == 0.0);
  CHECK(core::countSet(cov.inspected()) == 0);
  CHECK(cov.observe(view, {}) == 1600);
  CHECK(cov.cellComplete({0, 0}, 1.0, 0.0));
}

TEST_CASE("off-deck pixels never count, the deck fraction is of deck area", "[deck]") {
  core::BridgeGeometry g = test::rectangleDeck(60, 40);
  g.area = {{core::Vec2(0, 0), core::Vec2(60, 0), core::Vec2(60, 20), core::Vec2(0, 20)}};  // lower half only
  config::DeckConfig cfg;
  cfg.cell_size_m = 20.0;
  const DeckModel m = buildDeckModel(g, cfg, 20.0);
  Coverage cov(m);
  CHECK(cov.observe({core::Vec2(30, 20), 60, 40, 0}, {}) == 120 * 40);
  CHECK(cov.fraction() == 1.0);
  CHECK(cov.cellFraction({0, 1}) == 1.0);  // no deck area: nothing left to do
}

TEST_CASE("a cell is not complete while a standing vehicle hides a patch larger than allowed", "[deck]") {
  const DeckModel m = threeByTwo();
  Coverage cov(m);
  const core::OrientedBox view{core::Vec2(10, 10), 20, 20, 0};
  const core::OrientedBox car{core::Vec2(6, 6), 5, 1.8, 0};  // 10 x 4 px = 10 m^2 of 400 m^2
  cov.observe(view, {car});
  CHECK(cov.cellFraction({0, 0}) >= 0.97);
  CHECK(cov.largestUnseenPatch_m2({0, 0}) == Approx(10.0));
  CHECK_FALSE(cov.cellComplete({0, 0}, 0.97, 4.0));
  CHECK(cov.cellComplete({0, 0}, 0.97, 10.0));
  // Passing traffic: the car moved on and another one overlaps a corner of its old place.
  const core::OrientedBox later{core::Vec2(9, 7), 5, 1.8, 0};
  cov.observe(view, {later});
  CHECK(cov.largestUnseenPatch_m2({0, 0}) == Approx(2.0));  // 4 x 2 px left
  CHECK(cov.cellComplete({0, 0}, 0.97, 4.0));
  // Patches are per cell: the cell beside was never seen, this one stays as it is.
  CHECK(cov.largestUnseenPatch_m2({1, 0}) == Approx(400.0));
  CHECK(cov.largestUnseenPatch_m2({0, 1}) == Approx(400.0));
}
