#include "env/vehicles.hpp"

#include <catch2/catch.hpp>

using namespace shm;
using namespace shm::env;

TEST_CASE("only vehicles that can touch the camera footprint are kept", "[env]") {
  const core::OrientedBox view{core::Vec2(50, 50), 20.0, 20.0, 0.0};
  const std::vector<traffic::Footprint> fp = {
      {"in", "passenger", {core::Vec2(50, 50), 4.6, 1.9, 0.3}, 10.0},
      {"edge", "bus", {core::Vec2(64, 50), 12.0, 2.5, 0.0}, 10.0},   // reaches x = 58 < 60
      {"far", "truck", {core::Vec2(90, 50), 7.1, 2.4, 0.0}, 10.0},
      {"corner", "delivery", {core::Vec2(62, 62), 4.0, 2.0, M_PI / 4}, 10.0},  // may touch (60, 60)
  };
  std::vector<deck::VehicleView> out;
  vehiclesInView(fp, view, out);
  REQUIRE(out.size() == 3);
  CHECK(out[0].kind == deck::VehicleKind::Car);
  CHECK(out[1].kind == deck::VehicleKind::Bus);
  CHECK(out[2].kind == deck::VehicleKind::Van);
  CHECK(out[0].body_grey == deck::bodyGreyFor("in"));
  CHECK_FALSE(mayOverlap(fp[2].box, view));
}
