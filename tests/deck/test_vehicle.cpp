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
