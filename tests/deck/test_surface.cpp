#include <catch2/catch.hpp>

#include "core/error.hpp"
#include "deck/surface.hpp"
#include "fixture.hpp"

using namespace shm;
using namespace shm::deck;

namespace {

struct World {
  DeckModel model;
  GroundTruth truth;
};

World world(std::uint64_t seed) {
  config::DeckConfig dc;
  dc.cell_size_m = 30;
  World w{buildDeckModel(test::rectangleDeck(120, 60), dc, 30), {}};
  config::CrackConfig cc;
  cc.count = 3;
  cc.false_count = 2;
  core::Rng rng(seed);
  w.truth = placeFeatures(w.model, cc, rng);
  return w;
}

double mean(const core::Raster<std::uint8_t>& g, int r0, int r1, int c0, int c1) {
  double s = 0;
  for (int r = r0; r < r1; ++r)
    for (int c = c0; c < c1; ++c) s += g.at(r, c);
  return s / ((r1 - r0) * (c1 - c0));
}

}  // namespace

TEST_CASE("the same seed gives the same deck bytes, another seed does not", "[deck]") {
  const World a = world(5), b = world(5), c = world(6);
  const DeckTexture ta = renderDeckTexture(a.model, a.truth, 0.2, 77);
  const DeckTexture tb = renderDeckTexture(b.model, b.truth, 0.2, 77);
  const DeckTexture tc = renderDeckTexture(c.model, c.truth, 0.2, 78);
  REQUIRE(ta.grey().width == 600);
  REQUIRE(ta.grey().height == 300);
  CHECK(ta.grey().data == tb.grey().data);
  CHECK(ta.grey().data != tc.grey().data);
}

TEST_CASE("tiles drawn as frames read them make the image drawn whole, episode after episode", "[deck]") {
  const World a = world(5), b = world(9);
  const DeckTexture whole = renderDeckTexture(a.model, a.truth, 0.2, 77);
  DeckTexture pieces(a.model, 0.2);
  pieces.begin(b.truth, 12);
  pieces.grey(PixelBox{0, 0, 300, 600});  // a whole earlier episode, to be drawn over
  pieces.begin(a.truth, 77);
  // Boxes across tile borders and past the raster's edge, in no particular order.
  for (const PixelBox& box : {PixelBox{200, 450, 290, 700}, PixelBox{-40, -40, 10, 10}, PixelBox{120, 100, 140, 400},
                              PixelBox{0, 0, 300, 600}})
    pieces.grey(box);
  CHECK(pieces.grey().data == whole.grey().data);
}

TEST_CASE("a box reads its tiles only, and only after an episode began", "[deck]") {
  const World w = world(5);
  DeckTexture t(w.model, 0.2);
  CHECK_THROWS_WITH(t.grey(PixelBox{0, 0, 10, 10}), Catch::Contains("before an episode began"));
  CHECK_NOTHROW(t.grey(PixelBox{50, 50, 50, 80}));  // empty: nothing to draw
  t.begin(w.truth, 3);
  const core::Raster<std::uint8_t>& g = t.grey(PixelBox{0, 0, 10, 10});
  CHECK(mean(g, 0, 10, 0, 10) > 0.0);
  CHECK(mean(g, 200, 300, 400, 600) == 0.0);  // a tile nothing read is not drawn yet
}

TEST_CASE("concrete has texture at several scales around a mid grey", "[deck]") {
  const World w = world(1);
  const GroundTruth none;
  const DeckTexture t = renderDeckTexture(w.model, none, 0.2, 3);
  const core::Raster<std::uint8_t>& g = t.grey();
  const double m = mean(g, 0, g.height, 0, g.width);
  CHECK(m > 110);
  CHECK(m < 190);
  double var = 0;
  for (auto v : g.data) var += (v - m) * (v - m);
  CHECK(std::sqrt(var / g.data.size()) > 5.0);
  // Neighbouring pixels differ (grain and speckle), but 5 m patches differ too (blotches, light).
  int diff = 0;
  for (int c = 0; c + 1 < g.width; ++c) diff += g.at(10, c) != g.at(10, c + 1);
  CHECK(diff > g.width / 2);
  double lo = 255, hi = 0;
  for (int r = 0; r + 25 <= 150; r += 25)
    for (int c = 0; c + 25 <= 250; c += 25) {
      const double p = mean(g, r, r + 25, c, c + 25);
      lo = std::min(lo, p), hi = std::max(hi, p);
    }
  CHECK(hi - lo > 4.0);
}

TEST_CASE("lane markings follow the lane geometry", "[deck]") {
  const core::BridgeGeometry g = test::rectangleDeck(120, 60, 2);  // lanes at y = 28.25 and 31.75
  const auto marks = laneMarkings(g);
  REQUIRE(marks.size() == 1);
  int solid = 0, dashes = 0;
  for (const Stroke& s : marks[0].strokes) {
    const double y = s.centre.front().y();
    if (core::length(s.centre) > 100) {
      ++solid;
      CHECK((std::abs(y - 26.5) < 1e-6 || std::abs(y - 33.5) < 1e-6));  // outer edges
    } else {
      ++dashes;
      CHECK(std::abs(y - 30.0) < 1e-6);  // between the lanes
      CHECK(core::length(s.centre) <= 3.0 + 1e-9);
    }
  }
  CHECK(solid == 2);
  CHECK(dashes == 10);  // 120 m at a 12 m period
  // Painted bright on the texture.
  const World w = world(2);
  const DeckTexture t = renderDeckTexture(w.model, GroundTruth{}, 0.1, 3);
  CHECK(mean(t.grey(), 264, 266, 100, 1100) > 200);  // y = 26.45 m .. 26.55 m, the edge line
}

TEST_CASE("an over-fine texture is refused naming the setting and the limit", "[deck]") {
  const World w = world(1);
  CHECK_THROWS_WITH(renderDeckTexture(w.model, w.truth, 0.001, 1),
                    Catch::Contains("deck.resolution_m") && Catch::Contains("limits.max_raster_mb"));
  config::LimitsConfig tight;
  tight.max_raster_mb = 0.1;  // the 120 x 60 m deck at 0.2 m is 600 x 300 px, 0.18 MB
  CHECK_THROWS_WITH(renderDeckTexture(w.model, w.truth, 0.2, 1, tight), Catch::Contains("600 x 300 (0.18 MB)"));
}

TEST_CASE("the texture is at the camera GSD unless a resolution is configured", "[deck]") {
  const Camera cam = makeCamera(config::UavConfig{}, config::CameraConfig{});
  config::DeckConfig dc;
  CHECK(textureResolution(dc, cam) == Approx(100.0 / 512));
  dc.resolution_m = 0.1;
  CHECK(textureResolution(dc, cam) == 0.1);
}

TEST_CASE("a close-up patch draws the deck's features at its finer pixel", "[deck]") {
  World w = world(3);
  // A straight crack a third of a texture pixel wide, across a patch of the deck.
  config::CrackConfig cc;
  cc.min_length_m = cc.max_length_m = 4.0;
  cc.min_width_m = cc.max_width_m = 0.1;
  core::Rng rng(2);
  w.truth.cracks = {placed(makeCrack(CrackKind::Straight, cc, rng), core::Vec2(60, 20), 0.0)};
  w.truth.false_cracks.clear();
  const DeckTexture tex = renderDeckTexture(w.model, w.truth, 0.3, 5);
  core::Raster<std::uint8_t> patch(200, 100, 0.03);  // 6 m x 3 m from (57, 18.5)
  tex.drawPatch(core::Vec2(57, 18.5), patch);
  // The crack runs near row 50 (y = 20): at 3 px wide its core is dark, while the texture's
  // 0.3 m pixel mixes it with two thirds of concrete. Per column, the darkest pixel near it.
  const auto darkest = [](const core::Raster<std::uint8_t>& g, int r0, int r1, int c0, int c1) {
    double sum = 0;
    for (int c = c0; c < c1; ++c) {
      int least = 255;
      for (int r = r0; r < r1; ++r) least = std::min(least, int(g.at(r, c)));
      sum += least;
    }
    return sum / (c1 - c0);
  };
  const double crack = darkest(patch, 35, 65, 40, 160), beside = mean(patch, 70, 90, 40, 160);
  CHECK(beside > 110);
  CHECK(crack < beside - 45);
  const core::Raster<std::uint8_t>& g = tex.grey();
  const int tr = int(20.0 / 0.3), tc = int(60.0 / 0.3);
  CHECK(darkest(g, tr - 2, tr + 3, tc - 5, tc + 5) > crack + 20);
  // The same patch drawn twice is the same; the concrete's mean follows the texture's nearby.
  core::Raster<std::uint8_t> again(200, 100, 0.03);
  tex.drawPatch(core::Vec2(57, 18.5), again);
  CHECK(again.data == patch.data);
  CHECK(std::abs(beside - mean(g, tr + 3, tr + 7, tc - 10, tc + 10)) < 15);
  // Off the deck the patch shows the ground.
  core::Raster<std::uint8_t> off(20, 20, 0.03);
  tex.drawPatch(core::Vec2(-5, -5), off);
  CHECK(mean(off, 0, 20, 0, 20) < 80);
}

TEST_CASE("a close-up patch is refused before an episode began the texture", "[deck]") {
  const World w = world(1);
  const DeckTexture tex(w.model, 0.3);
  core::Raster<std::uint8_t> patch(10, 10, 0.05);
  CHECK_THROWS_AS(tex.drawPatch(core::Vec2(1, 1), patch), core::Error);
}
