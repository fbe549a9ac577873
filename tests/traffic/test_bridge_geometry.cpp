#include "traffic/bridge_geometry.hpp"

#include "core/error.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

using namespace shm;
using core::Vec2;

namespace {
core::LaneShape lane(core::Polyline shape, double width = 3.2) {
  return core::LaneShape{"e_0", "e", std::move(shape), width};
}
}  // namespace

TEST_CASE("straight lane along x gives a deck of lane length and width plus shoulders all round", "[traffic]") {
  const auto g = traffic::bridgeGeometry({lane({{100, 50}, {500, 50}}, 3.0)}, 1.0);
  CHECK(g.frame.angle == Approx(0.0).margin(1e-12));
  CHECK(g.length == Approx(402.0));
  CHECK(g.breadth == Approx(5.0));
  // Net (99, 47.5) is the deck's base corner.
  CHECK((g.frame.toLocal({99, 47.5}) - Vec2(0, 0)).norm() == Approx(0.0).margin(1e-9));
  CHECK((g.frame.toLocal({501, 52.5}) - Vec2(402, 5)).norm() == Approx(0.0).margin(1e-9));
}

TEST_CASE("the axis is the same whichever way the lane runs and is oriented towards +x", "[traffic]") {
  const double s = std::sqrt(0.5);
  const auto a = traffic::bridgeGeometry({lane({{0, 0}, {300 * s, 300 * s}})}, 0.0);
  const auto b = traffic::bridgeGeometry({lane({{300 * s, 300 * s}, {0, 0}})}, 0.0);
  CHECK(a.frame.angle == Approx(std::numbers::pi / 4));
  CHECK(b.frame.angle == Approx(std::numbers::pi / 4));
  CHECK(a.length == Approx(300.0));
  CHECK(a.breadth == Approx(3.2));
  const auto ns = traffic::bridgeGeometry({lane({{0, 200}, {0, 0}})}, 0.0);
  CHECK(ns.frame.angle == Approx(std::numbers::pi / 2));
}

TEST_CASE("principal axis weights segments by length", "[traffic]") {
  // A long east-west road and a short north-south spur: the axis follows the long road.
  const double angle = traffic::principalAxis({{{0, 0}, {400, 0}}, {{200, 0}, {200, 30}}});
  CHECK(std::abs(angle) < 0.01);
  // Many short vertices on a line count as much as one long segment.
  core::Polyline fine;
  for (int i = 0; i <= 100; ++i) fine.push_back({0, 4.0 * i});
  CHECK(std::abs(std::abs(traffic::principalAxis({fine, {{0, 0}, {40, 0}}})) - std::numbers::pi / 2) < 0.05);
}

TEST_CASE("curved lane: axis along the chord, breadth covers the sagitta", "[traffic]") {
  // Arc of radius 1000 m over 30 degrees centred on +y: chord along x.
  core::Polyline arc;
  const double r = 1000, half = 15.0 * std::numbers::pi / 180;
  for (int i = 0; i <= 60; ++i) {
    const double t = -half + 2 * half * i / 60.0;
    arc.push_back({r * std::sin(t), r * std::cos(t) - r});
  }
  const auto g = traffic::bridgeGeometry({lane(arc, 3.0)}, 0.0);
  CHECK(std::abs(g.frame.angle) < 1e-6);
  const double sagitta = r * (1 - std::cos(half));
  CHECK(g.breadth == Approx(sagitta + 3.0 * std::cos(half)).epsilon(0.01));
  CHECK(g.length == Approx(2 * r * std::sin(half) + 3.0 * std::sin(half)).epsilon(0.01));
}

TEST_CASE("no lanes is an error", "[traffic]") { CHECK_THROWS_AS(traffic::bridgeGeometry({}, 1.0), core::Error); }

TEST_CASE("SUMO front bumper convention: the footprint lies behind the reported position", "[traffic]") {
  core::Frame2 identity;
  // Heading east (SUMO 90 deg): body extends west of the front bumper.
  const auto east = traffic::footprintFromSumo(100, 20, 90, 5, 1.8, identity);
  CHECK(east.center.x() == Approx(97.5));
  CHECK(east.center.y() == Approx(20.0));
  CHECK(east.heading == Approx(0.0).margin(1e-12));
  // Heading north (SUMO 0 deg): body south of the bumper.
  const auto north = traffic::footprintFromSumo(100, 20, 0, 12, 2.5, identity);
  CHECK(north.center.x() == Approx(100.0));
  CHECK(north.center.y() == Approx(14.0));
  CHECK(north.heading == Approx(std::numbers::pi / 2));
  // Heading south-west (SUMO 225 deg): body towards north-east.
  const auto sw = traffic::footprintFromSumo(0, 0, 225, 2 * std::sqrt(2.0), 2, identity);
  CHECK(sw.center.x() == Approx(1.0));
  CHECK(sw.center.y() == Approx(1.0));
  // The front corners are at the reported point.
  const auto c = east.corners();
  CHECK((0.5 * (c[1] + c[2]) - Vec2(100, 20)).norm() == Approx(0.0).margin(1e-9));
}

TEST_CASE("footprints are expressed in the deck frame", "[traffic]") {
  const auto g = traffic::bridgeGeometry({lane({{0, 0}, {0, 100}})}, 0.0);  // north-south bridge
  const auto f = traffic::footprintFromSumo(0, 50, 0, 5, 1.8, g.frame);    // northbound car at mid-span
  CHECK(f.center.x() == Approx(47.5));
  CHECK(f.center.y() == Approx(1.6));
  CHECK(f.heading == Approx(0.0).margin(1e-12));
}

TEST_CASE("overlapsDeck tests the box against the deck area, not its bounding rectangle", "[traffic]") {
  // L-shaped deck: a lane along x and one along y.
  const auto g = traffic::bridgeGeometry({lane({{0, 0}, {100, 0}}, 4), lane({{0, 0}, {0, 100}}, 4)}, 0.0);
  auto box = [&](double x, double y) {
    core::OrientedBox b;
    b.center = g.frame.toLocal({x, y});
    b.length = 5;
    b.width = 2;
    b.heading = 0;
    return b;
  };
  CHECK(traffic::overlapsDeck(box(50, 0), g));
  CHECK(traffic::overlapsDeck(box(102, 0), g));   // tail still on the deck
  CHECK_FALSE(traffic::overlapsDeck(box(103, 0), g));
  CHECK_FALSE(traffic::overlapsDeck(box(50, 50), g));  // inside the bounding box, off the deck
}
