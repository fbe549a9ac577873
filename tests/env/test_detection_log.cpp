#include "env/detection_log.hpp"

#include "deck/camera.hpp"
#include "deck/surface.hpp"
#include "detect/canny.hpp"
#include "fixture.hpp"

#include <catch2/catch.hpp>

using namespace shm;
using namespace shm::env;

namespace {

// A detection along x from (x0, y) to (x1, y), 0.5 m wide.
detect::Detection along(double x0, double x1, double y) {
  detect::Detection d;
  d.region = {core::Vec2(0.5 * (x0 + x1), y), x1 - x0, 0.5, 0.0};
  d.axis = {core::Vec2(x0, y), core::Vec2(x1, y)};
  d.confidence = 0.8;
  return d;
}

}  // namespace

TEST_CASE("detection gap: overlapping regions touch - parallel ones are apart by their spacing", "[env]") {
  CHECK(detectionGap(along(0, 10, 0), along(5, 15, 0)) == Approx(0.0));
  CHECK(detectionGap(along(0, 10, 0), along(0, 10, 3)) == Approx(2.5));  // 3 m minus two half-widths
  CHECK(detectionGap(along(0, 10, 0), along(14, 20, 0)) == Approx(3.5));
}

TEST_CASE("the same crack seen again or its other end seen from the next cell is not new", "[env]") {
  DetectionLog log(2.0);
  CHECK(log.fresh({along(0, 10, 0)}) == std::vector<size_t>{0});
  log.add({along(0, 10, 0), {}, 0, 0.0});
  // Every pause re-detects the crack, slightly shifted by noise.
  CHECK(log.fresh({along(0.2, 9.8, 0.1)}).empty());
  // Seen from the neighbouring cell: the far part of the same crack, starting 1 m past the logged end.
  CHECK(log.fresh({along(11, 18, 0)}).empty());
  // A crack 10 m away is new.
  CHECK(log.fresh({along(0, 10, 10)}) == std::vector<size_t>{0});
}

TEST_CASE("duplicates within one frame count once", "[env]") {
  const DetectionLog log(2.0);
  const std::vector<size_t> fresh = log.fresh({along(0, 5, 0), along(5.5, 9, 0), along(0, 5, 30)});
  CHECK(fresh == std::vector<size_t>{0, 2});
}

TEST_CASE("a zero radius keeps every detection that does not overlap", "[env]") {
  DetectionLog log(0.0);
  log.add({along(0, 10, 0), {}, 0, 0.0});
  CHECK(log.fresh({along(0, 10, 1)}).size() == 1);
  CHECK(log.fresh({along(2, 8, 0)}).empty());
  CHECK(log.size() == 1);
}

TEST_CASE("a crack across the border of two neighbouring frames is logged once", "[env]") {
  const config::Settings s = test::smallSettings();
  const core::BridgeGeometry g = test::rectangleDeck(100, 60);
  const deck::Camera cam = deck::makeCamera(s.uav, s.camera);
  const deck::DeckModel model = deck::buildDeckModel(g, s.deck, cam.footprint_m);
  config::CrackConfig cfg;
  cfg.min_length_m = cfg.max_length_m = 12.0;
  cfg.min_width_m = cfg.max_width_m = 0.5;
  core::Rng rng(3);
  deck::GroundTruth truth;
  truth.cracks = {deck::placed(deck::makeCrack(deck::CrackKind::Straight, cfg, rng), core::Vec2(34, 45), 0.0)};
  const deck::DeckTexture tex = deck::renderDeckTexture(model, truth, cam.gsd_m, 5);
  const deck::FrameRenderer renderer(tex, cam, s.camera);
  const detect::CannyDetector canny{config::CannyConfig{}};

  DetectionLog log(s.env.dedupe_radius_m);
  core::Rng noise(6);
  deck::Frame f;
  for (double x : {30.0, 50.0}) {  // the frames meet at x = 40, the crack's middle
    renderer.render(core::Vec2(x, 45), {}, core::Vec2::Zero(), noise, f);
    const std::vector<detect::Detection> found = canny.detect(f.image, nullptr, detect::FrameGeometry::of(f));
    const detect::MatchResult m = detect::matchDetections(found, truth, {}, s.detect.match_tolerance_m);
    REQUIRE(m.cracks_detected == 1);  // each frame shows its half
    for (size_t i : log.fresh(found)) log.add({found[i], {}, 0, 0.0});
  }
  CHECK(log.size() == 1);
}
