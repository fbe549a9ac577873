#include <catch2/catch.hpp>

#include "deck/renderer.hpp"
#include "fixture.hpp"

#include <cstring>

using namespace shm;
using namespace shm::deck;

namespace {

// A 120 x 80 m deck, a 40 m footprint at 256 px (GSD 0.15625 m) and a texture at that GSD.
struct Scene {
  DeckModel model;
  GroundTruth truth;
  Camera camera;
  DeckTexture texture;
  config::CameraConfig cfg;
};

Scene scene(bool withCrack) {
  Scene s;
  config::UavConfig uav;
  uav.scan_range_m = 40;
  s.cfg.frame_px = 256;
  s.cfg.noise_sigma = 2.0;
  s.camera = makeCamera(uav, s.cfg);
  s.model = buildDeckModel(test::rectangleDeck(120, 80, 0), config::DeckConfig{}, s.camera.footprint_m);
  if (withCrack) {
    // A known straight crack, 10 m long and 0.6 m wide, in the middle of the deck.
    config::CrackConfig cc;
    cc.min_length_m = 10;
    cc.max_length_m = 10;
    cc.min_width_m = 0.6;
    cc.max_width_m = 0.6;
    core::Rng rng(1);
    s.truth.cracks.push_back(placed(makeCrack(CrackKind::Straight, cc, rng), core::Vec2(55, 41), 0.4));
  }
  s.texture = renderDeckTexture(s.model, s.truth, s.camera.gsd_m, 9);
  return s;
}

}  // namespace

TEST_CASE("a frame over a known crack is dark where the ground truth says", "[deck]") {
  const Scene s = scene(true);
  const FrameRenderer renderer(s.texture, s.camera, s.cfg);
  core::Rng rng(3);
  Frame f;
  renderer.render(core::Vec2(60, 40), {}, core::Vec2(0, 0), rng, f);
  REQUIRE(f.image.width == 256);
  CHECK(f.origin == core::Vec2(40, 20));
  // The ground truth in frame pixels: the mask over the frame's window of the deck.
  GroundTruth local = s.truth;
  local.cracks[0] = placed(s.truth.cracks[0], -f.origin, 0.0);
  const core::Mask gt = groundTruthMask(local, 256, 256, f.gsd_m);
  double in = 0, out = 0;
  size_t nIn = 0, nOut = 0;
  for (int r = 0; r < 256; ++r)
    for (int c = 0; c < 256; ++c) {
      const bool crack = gt.at(r, c) == kMaskCrack;
      (crack ? in : out) += f.image.at(r, c);
      (crack ? nIn : nOut) += 1;
    }
  REQUIRE(nIn > 100);
  CHECK(in / nIn < 0.5 * (out / nOut));
  // And dark crack pixels are only where the truth is: outside it nothing is that dark.
  size_t darkOutside = 0;
  for (int r = 0; r < 256; ++r)
    for (int c = 0; c < 256; ++c) darkOutside += gt.at(r, c) == 0 && f.image.at(r, c) < 60;
  CHECK(darkOutside < nIn / 10);
}

TEST_CASE("the occlusion mask equals the rasterised vehicle footprints", "[deck]") {
  const Scene s = scene(false);
  const FrameRenderer renderer(s.texture, s.camera, s.cfg);
  const std::vector<VehicleView> cars{
      {core::OrientedBox{core::Vec2(62, 43), 4.6, 1.9, 0.3}, VehicleKind::Car, 200},
      {core::OrientedBox{core::Vec2(50, 30), 12.0, 2.5, -1.2}, VehicleKind::Bus, 180},
      {core::OrientedBox{core::Vec2(79, 58), 16.0, 2.5, 0.0}, VehicleKind::Truck, 90},  // partly outside
  };
  core::Rng rng(4);
  Frame f;
  renderer.render(core::Vec2(60, 40), cars, core::Vec2(1, 0), rng, f);
  core::Mask expect(256, 256, f.gsd_m);
  for (const VehicleView& v : cars) {
    core::OrientedBox b = v.box;
    b.center -= f.origin;
    core::fillBox(expect, b);
  }
  CHECK(f.occlusion.data == expect.data);
  CHECK(core::countSet(expect) > 1000);
}

TEST_CASE("frames are a crop of the deck texture, with noise and blur on top", "[deck]") {
  Scene s = scene(false);
  s.cfg.noise_sigma = 0.0;
  const FrameRenderer exact(s.texture, s.camera, s.cfg);
  core::Rng rng(5);
  Frame f;
  exact.render(core::Vec2(60, 40), {}, core::Vec2(0, 0), rng, f);
  const int dr = int(std::lround(20 / s.camera.gsd_m)), dc = int(std::lround(40 / s.camera.gsd_m));
  for (int r = 0; r < 256; r += 17)
    for (int c = 0; c < 256; c += 13) CHECK(f.image.at(r, c) == s.texture.grey().at(r + dr, c + dc));
  // Beyond the deck's extent the frame shows the outside grey.
  exact.render(core::Vec2(5, 5), {}, core::Vec2(0, 0), rng, f);
  CHECK(f.image.at(0, 0) == kOutsideGrey);

  Image a(64, 64, 1, 100), b = a, c = a;
  const SensorNoise noise(3.0, 64);
  noise.apply(a, 42);
  noise.apply(b, 42);
  noise.apply(c, 43);
  CHECK(a.data == b.data);
  CHECK(a.data != c.data);
  for (int r = 1; r < 64; ++r) CHECK(std::memcmp(a.row(r), a.row(r - 1), 64) != 0);
  double m = 0, v = 0;
  for (auto x : a.data) m += x;
  m /= a.data.size();
  for (auto x : a.data) v += (x - m) * (x - m);
  CHECK(m == Approx(100).margin(0.3));
  CHECK(std::sqrt(v / a.data.size()) == Approx(3.0).margin(0.4));

  Image edge(20, 3, 1, 0);
  for (int r = 0; r < 3; ++r)
    for (int c = 10; c < 20; ++c) edge.at(r, c) = 200;
  motionBlur(edge, 5, true);
  CHECK(edge.at(1, 7) == 0);
  CHECK(edge.at(1, 10) == 120);  // 3 of 5 bright
  CHECK(edge.at(1, 13) == 200);
  CHECK(edge.at(0, 10) == edge.at(2, 10));
  // Along columns the same kernel: the transposed edge blurs alike.
  Image col(3, 20, 1, 0);
  for (int r = 10; r < 20; ++r)
    for (int c = 0; c < 3; ++c) col.at(r, c) = 200;
  motionBlur(col, 5, false);
  CHECK(col.at(7, 1) == 0);
  CHECK(col.at(10, 1) == 120);
  CHECK(col.at(13, 1) == 200);
}

TEST_CASE("a close-up is the deck at the finer pixel with the vehicles on it hiding it", "[deck]") {
  const Scene s = scene(true);
  const FrameRenderer r(s.texture, s.camera, s.cfg);
  core::Rng rng(3);
  Frame c;
  const double gsd = s.camera.gsd_m / 4;
  const VehicleView car{core::OrientedBox{core::Vec2(53, 43), 4.6, 1.9, 0.0}, VehicleKind::Car, 200};
  r.renderCloseUp(core::Vec2(50, 40), 160, gsd, {car}, rng, c);
  CHECK(c.image.width == 160);
  CHECK(c.image.height == 160);
  CHECK(c.gsd_m == gsd);
  CHECK(c.origin == core::Vec2(50, 40));
  CHECK(c.occlusion.resolution == gsd);
  // The car covers its footprint in close-up pixels: 4.6 m x 1.9 m.
  int hidden = 0;
  for (std::uint8_t v : c.occlusion.data) hidden += v != 0;
  CHECK(hidden == Approx(4.6 * 1.9 / (gsd * gsd)).epsilon(0.1));
  // The crack is dark on its spine at the close-up's pixel; at most a frame's side is drawn.
  int onSpine = 0, dark = 0;
  for (const core::Polyline& line : s.truth.cracks[0].spine)
    for (const core::Vec2& p : line) {
      const int row = int((p.y() - 40) / gsd), col = int((p.x() - 50) / gsd);
      if (row < 0 || col < 0 || row >= 160 || col >= 160 || c.occlusion.at(row, col)) continue;
      ++onSpine;
      dark += c.image.at(row, col) < 90;
    }
  CHECK(onSpine > 0);
  CHECK(dark == onSpine);
  r.renderCloseUp(core::Vec2(50, 40), 4096, gsd, {}, rng, c);
  CHECK(c.image.width == s.camera.frame_px);
}
