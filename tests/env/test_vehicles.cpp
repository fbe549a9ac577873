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

TEST_CASE("a detection on a marked vehicle is one; a crack's piece beside it is not", "[env]") {
  // A 20 x 20 m frame at 0.1 m/px with its corner at (100, 200); a vehicle marked over
  // x in [105, 110], y in [205, 207].
  const core::Vec2 origin(100, 200);
  core::Mask hidden(200, 200, 0.1);
  for (int r = 50; r < 70; ++r)
    for (int c = 50; c < 100; ++c) hidden.at(r, c) = 1;
  const auto det = [](core::Vec2 a, core::Vec2 b) {
    detect::Detection d;
    d.region = {0.5 * (a + b), (b - a).norm(), 0.3, std::atan2(b.y() - a.y(), b.x() - a.x())};
    d.axis = {a, b};
    return d;
  };
  CHECK(onVehicle(det({106, 206}, {109, 206}), hidden, origin, 0.1));   // inside
  CHECK(onVehicle(det({104, 206}, {109.5, 206}), hidden, origin, 0.1)); // mostly inside
  CHECK_FALSE(onVehicle(det({101, 210}, {115, 210}), hidden, origin, 0.1));  // beside it
  CHECK_FALSE(onVehicle(det({100, 206}, {104.8, 206}), hidden, origin, 0.1)); // a crack running under it
  CHECK_FALSE(onVehicle(det({130, 206}, {140, 206}), hidden, origin, 0.1));  // off the frame
  detect::Detection blob;  // no axis: the centre decides
  blob.region = {core::Vec2(107, 206), 1.0, 1.0, 0.0};
  CHECK(onVehicle(blob, hidden, origin, 0.1));
}

TEST_CASE("a cell stands when the centre of a vehicle slower than the limit lies in it", "[env]") {
  const deck::Grid g{10.0, 3, 2};
  const std::vector<traffic::Footprint> fp = {
      {"queued", "passenger", {core::Vec2(5, 5), 4.6, 1.9, 0.0}, 0.0},
      {"creeping", "passenger", {core::Vec2(11, 5), 4.6, 1.9, 0.0}, 0.9},   // its tail reaches cell (0, 0)
      {"passing", "truck", {core::Vec2(25, 15), 7.1, 2.4, 0.0}, 13.9},
      {"off the grid", "passenger", {core::Vec2(35, 5), 4.6, 1.9, 0.0}, 0.0},
  };
  CHECK(standingCells(fp, g, 1.0) == std::vector<std::uint8_t>{1, 1, 0, 0, 0, 0});
  CHECK(standingCells(fp, g, 0.5) == std::vector<std::uint8_t>{1, 0, 0, 0, 0, 0});
  CHECK(standingCells(fp, g, 20.0) == std::vector<std::uint8_t>{1, 1, 0, 0, 0, 1});
}
