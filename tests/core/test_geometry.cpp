#include <catch2/catch.hpp>

#include "core/geometry.hpp"

#include <cmath>

using namespace shm::core;

TEST_CASE("oriented box corners follow heading", "[core]") {
  OrientedBox b{Vec2(10, 5), 4.0, 2.0, M_PI / 2};
  auto c = b.corners();
  // Heading +y: length runs along y, width along x.
  CHECK(c[0].x() == Approx(11.0));
  CHECK(c[0].y() == Approx(3.0));
  CHECK(c[2].x() == Approx(9.0));
  CHECK(c[2].y() == Approx(7.0));
  CHECK(signedArea(Polygon(c.begin(), c.end())) == Approx(8.0));
}

TEST_CASE("frame round trip and axis", "[core]") {
  Frame2 f{Vec2(100, 50), M_PI / 4};
  Vec2 p(103, 57);
  Vec2 q = f.toParent(f.toLocal(p));
  CHECK((p - q).norm() < 1e-9);
  // A point one metre along the frame's axis has local coordinates (1, 0).
  Vec2 l = f.toLocal(f.origin + direction(M_PI / 4));
  CHECK(l.x() == Approx(1.0));
  CHECK(std::abs(l.y()) < 1e-12);
}

TEST_CASE("thickened polyline covers a bend without gaps", "[core]") {
  Polyline l{Vec2(0, 0), Vec2(10, 0), Vec2(10, 10)};
  auto parts = thickenPolyline(l, 2.0);
  double area = 0;
  for (auto& p : parts) area += std::abs(signedArea(p));
  // Two 10x2 strips plus two wedges of a quarter turn (each a right triangle of legs 1).
  CHECK(area == Approx(40.0 + 1.0));
  CHECK(contains(parts[0], Vec2(5, 0.5)));
  CHECK(length(l) == Approx(20.0));
}

TEST_CASE("point-segment and segment-segment distances", "[core]") {
  CHECK(pointSegmentDistance(Vec2(5, 3), Vec2(0, 0), Vec2(10, 0)) == Approx(3.0));
  CHECK(pointSegmentDistance(Vec2(13, 4), Vec2(0, 0), Vec2(10, 0)) == Approx(5.0));
  CHECK(segmentDistance(Vec2(0, 0), Vec2(10, 0), Vec2(5, -1), Vec2(5, 1)) == 0.0);
  CHECK(segmentDistance(Vec2(0, 0), Vec2(10, 0), Vec2(0, 2), Vec2(10, 2)) == Approx(2.0));
}
