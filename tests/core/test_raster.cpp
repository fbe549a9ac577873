#include <catch2/catch.hpp>

#include "core/raster.hpp"

#include <cmath>

using namespace shm::core;

TEST_CASE("axis-aligned box fills exactly its pixels", "[core]") {
  Mask m(20, 10, 0.5);
  // 2 m x 1 m box centred at (3, 2): x in [2, 4), y in [1.5, 2.5) -> 4 x 2 pixels.
  size_t n = fillBox(m, OrientedBox{Vec2(3, 2), 2.0, 1.0, 0.0});
  CHECK(n == 8);
  CHECK(countSet(m) == 8);
  CHECK(m.at(3, 4) == 1);   // centre (2.25, 1.75)
  CHECK(m.at(4, 7) == 1);   // centre (3.75, 2.25)
  CHECK(m.at(2, 4) == 0);
  CHECK(m.at(3, 8) == 0);
}

TEST_CASE("rotating a box by 90 degrees transposes its pixels", "[core]") {
  Mask a(40, 40, 0.25), b(40, 40, 0.25);
  fillBox(a, OrientedBox{Vec2(5, 5), 3.0, 1.0, 0.0});
  fillBox(b, OrientedBox{Vec2(5, 5), 3.0, 1.0, M_PI / 2});
  CHECK(countSet(a) == countSet(b));
  for (int r = 0; r < 40; ++r)
    for (int c = 0; c < 40; ++c) CHECK(a.at(r, c) == b.at(c, r));
}

TEST_CASE("a 45 degree box covers its area", "[core]") {
  Mask m(200, 200, 0.05);
  size_t n = fillBox(m, OrientedBox{Vec2(5, 5), 4.0, 2.0, M_PI / 4});
  CHECK(double(n) * 0.05 * 0.05 == Approx(8.0).epsilon(0.02));
  CHECK(m.at(100, 100) == 1);
  CHECK(m.at(100, 140) == 0);  // (7, 5) is outside: the box is only ~1.4 m wide along x there
}

TEST_CASE("shapes are clipped at the raster edge", "[core]") {
  Mask m(10, 10, 1.0);
  size_t n = fillBox(m, OrientedBox{Vec2(0, 0), 4.0, 4.0, 0.0});
  CHECK(n == 4);  // only the quarter inside [0, 10)^2
  n = fillBox(m, OrientedBox{Vec2(-20, -20), 4.0, 4.0, 0.3});
  CHECK(n == 0);
}
