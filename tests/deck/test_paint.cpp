#include <catch2/catch.hpp>

#include "deck/paint.hpp"

using namespace shm;
using namespace shm::deck;

TEST_CASE("a stroke covers its pixels once at its opacity", "[deck]") {
  // 4 m long, 1 m wide along y = 5 at 0.5 m/px: rows 9 and 10, columns 4..11.
  const Stroke s{{core::Vec2(2, 5), core::Vec2(4, 5), core::Vec2(6, 5)}, {1.0, 1.0, 1.0}, 20, 0.8};
  const auto px = strokePixels(s, 40, 20, 0.5);
  CHECK(px.size() == 16);
  for (const PixelCover& p : px) {
    CHECK(p.alpha == Approx(0.8));
    CHECK((p.row == 9 || p.row == 10));
  }
}

TEST_CASE("a hairline is drawn one pixel wide and proportionally fainter", "[deck]") {
  const Stroke s{{core::Vec2(1, 2.25), core::Vec2(9, 2.25)}, {0.1, 0.1}, 0, 1.0};
  const auto px = strokePixels(s, 20, 10, 0.5);
  CHECK(px.size() == 16);  // one row of pixels along 8 m
  for (const PixelCover& p : px) CHECK(p.alpha == Approx(0.2));
}

TEST_CASE("painting blends towards the tone, marking sets a mask", "[deck]") {
  core::Raster<std::uint8_t> grey(10, 10, 1.0, 200);
  Marking m;
  m.fills = {Fill{{core::Vec2(2, 2), core::Vec2(5, 2), core::Vec2(5, 4), core::Vec2(2, 4)}, 0, 0.5}};
  paint(grey, m);
  CHECK(grey.at(3, 3) == 100);
  CHECK(grey.at(5, 3) == 200);
  core::Mask mask(10, 10, 1.0);
  CHECK(markPixels(mask, m, 3) == 6);
  CHECK(mask.at(2, 4) == 3);
}

TEST_CASE("clearance measures the gap between painted extents", "[deck]") {
  Marking a, b, c;
  a.strokes = {Stroke{{core::Vec2(0, 0), core::Vec2(10, 0)}, {1.0, 1.0}, 0, 1}};
  b.strokes = {Stroke{{core::Vec2(0, 5), core::Vec2(10, 5)}, {1.0, 1.0}, 0, 1}};
  CHECK(clearance(a, b) == Approx(4.0));
  b.strokes[0].centre = {core::Vec2(5, -3), core::Vec2(5, 3)};  // crossing
  CHECK(clearance(a, b) == 0.0);
  // A marking inside a large fill overlaps it although no edges are near.
  c.fills = {Fill{{core::Vec2(-50, -50), core::Vec2(50, -50), core::Vec2(50, 50), core::Vec2(-50, 50)}, 0, 1}};
  CHECK(clearance(a, c) == 0.0);
  const Marking moved = transformed(a, core::Vec2(0, 10), M_PI / 2);
  CHECK((moved.strokes[0].centre[1] - core::Vec2(0, 20)).norm() < 1e-12);
}
