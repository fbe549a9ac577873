#include <catch2/catch.hpp>

#include "deck/vehicle.hpp"

using namespace shm;
using namespace shm::deck;

TEST_CASE("vehicle kinds from SUMO type names", "[deck]") {
  CHECK(vehicleKind("truck") == VehicleKind::Truck);
  CHECK(vehicleKind("trailer_40t") == VehicleKind::Truck);
  CHECK(vehicleKind("Bus") == VehicleKind::Bus);
  CHECK(vehicleKind("delivery") == VehicleKind::Van);
  CHECK(vehicleKind("passenger") == VehicleKind::Car);
  CHECK(bodyGreyFor("veh12") == bodyGreyFor("veh12"));
}

TEST_CASE("a vehicle shows body, darker windows and a shadow", "[deck]") {
  Image frame(100, 100, 1, 150);
  core::Mask occ(100, 100, 0.1);
  // A 4.5 x 1.8 m car heading +x at (5, 5) m in a 10 x 10 m frame at 0.1 m/px.
  const VehicleView car{core::OrientedBox{core::Vec2(5, 5), 4.5, 1.8, 0.0}, VehicleKind::Car, 220};
  drawVehicles(frame, occ, {car}, core::Vec2(0, 0), 0.1);
  CHECK(int(frame.at(50, 30)) == 220);      // (3.05, 5.05): the boot, body paint
  CHECK(int(frame.at(50, 57)) < 60);            // (5.75, 5.05): windscreen, 0.36-1.17 m ahead of centre
  CHECK(int(frame.at(50, 85)) == 150);          // beyond the front bumper at 7.25 m, deck
  CHECK(occ.at(50, 57) == 1);
  CHECK(occ.at(50, 85) == 0);
  // The shadow falls beyond the body towards +x, +y, darkening the deck but not occluding it.
  // A 1.5 m car casts its shadow (0.83, 0.68) m away: (5.05, 6.35) is in it, off the body.
  CHECK(int(frame.at(63, 50)) == int(150 * 0.55));
  CHECK(occ.at(63, 50) == 0);
  CHECK(int(frame.at(68, 50)) == 150);  // (5.05, 6.85): beyond the shadow
}

TEST_CASE("a vehicle's drawn extent holds every pixel its drawing changes, and the margin round it", "[deck]") {
  // A car, a truck (long shadow) and a turned van in a 30 x 20 m frame at 0.1 m/px.
  const std::vector<VehicleView> vehicles = {
      {core::OrientedBox{core::Vec2(6, 6), 4.5, 1.8, 0.0}, VehicleKind::Car, 40},
      {core::OrientedBox{core::Vec2(18, 8), 12.0, 2.5, 0.0}, VehicleKind::Truck, 228},
      {core::OrientedBox{core::Vec2(10, 15), 5.0, 2.0, 0.7}, VehicleKind::Van, 135},
  };
  const Image deck(300, 200, 1, 150);
  Image frame = deck;
  core::Mask occ(300, 200, 0.1);
  drawVehicles(frame, occ, vehicles, core::Vec2(0, 0), 0.1);
  core::Mask bare(300, 200, 0.1), grown(300, 200, 0.1);
  const size_t n0 = markDrawnExtents(bare, vehicles, core::Vec2(0, 0), 0.1, 0.0);
  const size_t n1 = markDrawnExtents(grown, vehicles, core::Vec2(0, 0), 0.1, 0.5);
  CHECK(n0 == core::countSet(bare));
  CHECK(n1 > n0);
  int changed = 0;
  for (int r = 0; r < 200; ++r)
    for (int c = 0; c < 300; ++c) {
      if (occ.at(r, c)) CHECK(bare.at(r, c));  // the body
      if (bare.at(r, c)) CHECK(grown.at(r, c));
      if (frame.at(r, c) == deck.at(r, c)) continue;
      ++changed;
      CHECK(bare.at(r, c));  // body, windows and shadow
    }
  CHECK(changed > 0);
  // The margin: 0.4 m beyond the truck's shadow (which reaches y = 8 + 1.25 + 0.45 * 3.6) is
  // marked, 0.8 m beyond it is not; nor is open deck far from every vehicle.
  const double shadowTop = 8 + 1.25 + 0.45 * 3.6;
  CHECK(grown.at(int((shadowTop + 0.4) / 0.1), 180));
  CHECK_FALSE(bare.at(int((shadowTop + 0.4) / 0.1), 180));
  CHECK_FALSE(grown.at(int((shadowTop + 0.8) / 0.1), 180));
  CHECK_FALSE(grown.at(10, 280));
  // In a frame whose corner sits elsewhere on the deck, the same vehicle lands on other pixels.
  core::Mask moved(300, 200, 0.1);
  markDrawnExtents(moved, {vehicles[0]}, core::Vec2(2, 1), 0.1, 0.0);
  CHECK(moved.at(50, 40));       // deck (6.05, 6.05) - (2, 1)
  CHECK(moved.at(50, 60));        // deck (8.05, 6.05): the bonnet
  CHECK_FALSE(moved.at(50, 80));  // deck (10.05, 6.05): beyond the car and its shadow
}

TEST_CASE("the drawn extent is the hull of body and shadow", "[deck]") {
  const VehicleView car{core::OrientedBox{core::Vec2(0, 0), 4.0, 2.0, 0.0}, VehicleKind::Car, 200};
  const core::Polygon p = drawnExtent(car);
  CHECK(p.size() >= 4);
  CHECK(core::signedArea(p) > 0.0);  // counter-clockwise
  CHECK(core::contains(p, core::Vec2(0, 0)));
  CHECK(core::contains(p, core::Vec2(2.0 + 0.5 * 0.55 * 1.5, 1.0 + 0.5 * 0.45 * 1.5)));  // between body and shadow corners
  CHECK_FALSE(core::contains(p, core::Vec2(-2.2, 0)));
  CHECK(core::contains(drawnExtent(car, 0.5), core::Vec2(-2.4, 0)));
  CHECK(core::signedArea(drawnExtent(car, 0.5)) > core::signedArea(p));
}
