#include "traffic/occupancy.hpp"

#include "core/error.hpp"
#include "traffic/bridge_geometry.hpp"

#include <catch2/catch.hpp>
#include <numbers>

using namespace shm;

namespace {
// A 20 m x 10 m deck: one lane along x of width 10, no shoulder, from the origin.
core::BridgeGeometry rectDeck() {
  return traffic::bridgeGeometry({core::LaneShape{"e_0", "e", {{0, 5}, {20, 5}}, 10.0}}, 0.0);
}
traffic::Footprint car(double cx, double cy, double length, double width, double heading) {
  core::OrientedBox box;
  box.center = {cx, cy};
  box.length = length;
  box.width = width;
  box.heading = heading;
  return traffic::Footprint{std::string("v"), std::string("passenger"), box, 0.0};
}
}  // namespace

TEST_CASE("rasterising a known rectangle gives exactly its pixels", "[traffic]") {
  traffic::Occupancy occ(rectDeck(), 1.0);
  occ.update({car(5, 3, 4, 2, 0)});  // x in [3, 7], y in [2, 4]
  CHECK(occ.coveredPixels() == 8);
  for (int r = 0; r < 10; ++r)
    for (int c = 0; c < 20; ++c) CHECK(occ.occupied().at(r, c) == ((c >= 3 && c < 7 && r >= 2 && r < 4) ? 1 : 0));
  CHECK(occ.fraction() == Approx(8.0 / 200.0));
  CHECK(occ.vehicles() == 1);
}

TEST_CASE("a rotated rectangle covers the rotated pixels", "[traffic]") {
  traffic::Occupancy occ(rectDeck(), 1.0);
  occ.update({car(5, 5, 4, 2, std::numbers::pi / 2)});  // now 2 wide in x, 4 long in y
  CHECK(occ.coveredPixels() == 8);
  CHECK(occ.occupied().at(3, 4) == 1);
  CHECK(occ.occupied().at(6, 5) == 1);
  CHECK(occ.occupied().at(5, 3) == 0);
  CHECK(occ.occupied().at(2, 4) == 0);
  // 45 degrees: a 4 x 4 square rotated covers its area (16 m^2) up to pixel effects.
  occ.update({car(10, 5, 4, 4, std::numbers::pi / 4)});
  CHECK(occ.coveredPixels() >= 12);
  CHECK(occ.coveredPixels() <= 20);
  CHECK(occ.occupied().at(5, 10) == 1);
  CHECK(occ.occupied().at(3, 8) == 0);  // the square's corner region is off the rotated box
}

TEST_CASE("footprints are clipped at the deck edge", "[traffic]") {
  traffic::Occupancy occ(rectDeck(), 1.0);
  occ.update({car(19, 9, 4, 4, 0)});  // x in [17, 21], y in [7, 11]: 3 x 3 pixels on the deck
  CHECK(occ.coveredPixels() == 9);
  occ.update({car(-10, 5, 4, 2, 0)});  // fully off the deck
  CHECK(occ.coveredPixels() == 0);
  CHECK(occ.fraction() == 0.0);
}

TEST_CASE("update replaces the previous state and overlaps count once", "[traffic]") {
  traffic::Occupancy occ(rectDeck(), 1.0);
  occ.update({car(5, 3, 4, 2, 0), car(6, 3, 4, 2, 0)});
  CHECK(occ.coveredPixels() == 10);
  occ.update({car(15, 7, 2, 2, 0)});
  CHECK(occ.coveredPixels() == 4);
  CHECK(core::countSet(occ.occupied()) == 4);
  occ.update({});
  CHECK(core::countSet(occ.occupied()) == 0);
  CHECK(occ.vehicles() == 0);
}

TEST_CASE("cells mark traffic present where a vehicle covers deck pixels", "[traffic]") {
  traffic::Occupancy occ(rectDeck(), 0.5);
  occ.update({car(6, 2, 4, 2, 0)});  // x in [4, 8] spans cells 0 and 1 of 5 m cells, y in [1, 3] row 0
  const auto cells = occ.cells(5.0, 4, 2);
  CHECK(cells == std::vector<std::uint8_t>{1, 1, 0, 0, 0, 0, 0, 0});
  CHECK_THROWS_AS(occ.cells(0.0, 4, 2), core::Error);
}

TEST_CASE("TrafficStats averages vehicles and occupancy over steps", "[traffic]") {
  traffic::Occupancy occ(rectDeck(), 1.0);
  traffic::TrafficStats stats;
  occ.update({car(5, 3, 4, 2, 0)});
  stats.add(occ);
  occ.update({});
  stats.add(occ);
  CHECK(stats.samples() == 2);
  CHECK(stats.meanVehicles() == Approx(0.5));
  CHECK(stats.meanOccupancy() == Approx(4.0 / 200.0));
}
