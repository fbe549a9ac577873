#include "env/metrics.hpp"

#include "deck/camera.hpp"
#include "deck/surface.hpp"
#include "detect/canny.hpp"
#include "fixture.hpp"

#include <catch2/catch.hpp>

using namespace shm;
using namespace shm::env;

TEST_CASE("metrics count steps pauses skips revisits and reward", "[env]") {
  MetricsTracker t;
  t.begin(4);
  t.step({Action::Right, false, false}, false, 4.0);
  t.step({Action::Pause, true, false}, false, 0.0);
  t.step({Action::Pause, false, false}, false, 0.0);
  t.step({Action::Left, false, true}, true, -2.0);
  const EpisodeMetrics m = t.snapshot(12.5, 0.75, false, true);
  CHECK(m.steps == 4);
  CHECK(m.moves == 2);
  CHECK(m.pauses == 2);
  CHECK(m.forced_pauses == 1);
  CHECK(m.skips == 1);
  CHECK(m.revisits == 1);
  CHECK(m.total_reward == Approx(2.0));
  CHECK(m.completion_time_s == 12.5);
  CHECK(m.coverage == 0.75);
  CHECK(m.truncated);
  CHECK_FALSE(m.completed);
  CHECK(m.cracks_total == 4);
}

TEST_CASE("cracks detected counts distinct real cracks - false detections the rest", "[env]") {
  MetricsTracker t;
  t.begin(3);
  t.detection({detect::MatchKind::TrueCrack, 1, 0.0});
  t.detection({detect::MatchKind::TrueCrack, 1, 0.5});  // the same crack, found apart
  t.detection({detect::MatchKind::TrueCrack, 2, 0.0});
  t.detection({detect::MatchKind::FalseCrack, 0, 0.0});
  t.detection({detect::MatchKind::Vehicle, 3, 0.0});
  t.detection({detect::MatchKind::Other, -1, 0.0});
  const EpisodeMetrics m = t.snapshot(0, 0, false, false);
  CHECK(m.detections == 6);
  CHECK(m.cracks_detected == 2);
  CHECK(m.false_detections == 3);
  CHECK(m.false_on_false_cracks == 1);
  CHECK(m.false_on_vehicles == 1);
  CHECK(m.false_other == 1);
}

TEST_CASE("mean vehicles and occupancy are averaged over the sampled frames", "[env]") {
  core::BridgeGeometry g;
  g.length = 20;
  g.breadth = 10;
  g.area = {{core::Vec2(0, 0), core::Vec2(20, 0), core::Vec2(20, 10), core::Vec2(0, 10)}};
  traffic::Occupancy occ(g, 0.5);
  MetricsTracker t;
  t.begin(0);
  occ.update({});
  t.traffic(occ);
  occ.update({{"a", "passenger", core::OrientedBox{core::Vec2(5, 5), 4.0, 2.0, 0.0}, 0.0},
              {"b", "passenger", core::OrientedBox{core::Vec2(15, 5), 4.0, 2.0, 0.0}, 0.0}});
  t.traffic(occ);
  const EpisodeMetrics m = t.snapshot(0, 0, false, false);
  CHECK(m.mean_vehicles_on_deck == Approx(1.0));
  CHECK(m.mean_occupancy == Approx(0.5 * 16.0 / 200.0));
}

namespace {

// A crack of `kind` `length` m long and `width` m wide, placed along +x from `at`.
deck::Crack crackAt(const core::Vec2& at, double length, double width, std::uint64_t seed) {
  config::CrackConfig cfg;
  cfg.min_length_m = cfg.max_length_m = length;
  cfg.min_width_m = cfg.max_width_m = width;
  core::Rng rng(seed);
  return deck::placed(deck::makeCrack(deck::CrackKind::Straight, cfg, rng), at, 0.0);
}

}  // namespace

TEST_CASE("misses on a crafted deck: hidden under a parked truck, too narrow, scored low", "[env]") {
  const config::Settings s = test::smallSettings();
  const core::BridgeGeometry g = test::rectangleDeck(100, 60);
  const deck::Camera cam = deck::makeCamera(s.uav, s.camera);
  const deck::DeckModel model = deck::buildDeckModel(g, s.deck, cam.footprint_m);
  deck::GroundTruth truth;
  truth.cracks = {crackAt({27, 45}, 6.0, 0.4, 1),     // under the truck in every frame
                  crackAt({47, 45}, 6.0, 0.002, 2),   // a hundredth of a pixel
                  crackAt({67, 45}, 6.0, 0.4, 3)};    // plain to see; the detector is too strict for it
  const deck::DeckTexture tex = deck::renderDeckTexture(model, truth, cam.gsd_m, 9);
  const deck::FrameRenderer renderer(tex, cam, s.camera);
  config::CannyConfig strict;
  strict.score_threshold = 0.99;
  const detect::CannyDetector canny(strict);
  const deck::VehicleView truck{core::OrientedBox{core::Vec2(30, 45), 12.0, 8.0, 0.0}, deck::VehicleKind::Truck, 220};

  MetricsTracker t;
  t.begin(3);
  t.trackMisses(truth.cracks, cam.gsd_m, s.camera.noise_sigma, s.detect.match_tolerance_m);
  core::Rng noise(4);
  deck::Frame f;
  for (double x : {30.0, 30.0, 50.0, 70.0, 90.0}) {  // the first cell twice: a pause
    renderer.render(core::Vec2(x, 45), {truck}, core::Vec2::Zero(), noise, f);
    const detect::FrameGeometry where = detect::FrameGeometry::of(f);
    const std::vector<detect::Detection> found = canny.detect(f.image, &f.occlusion, where);
    t.frame(f, f.occlusion, found, [&] { return canny.candidates(f.image, &f.occlusion, where); });
  }
  const std::vector<deck::MissRow> misses = t.misses();
  REQUIRE(misses.size() == 3);
  CHECK(misses[0].reason == deck::MissReason::NeverSeen);
  CHECK(misses[0].evidence.frames_unoccluded == 0);
  CHECK(misses[1].reason == deck::MissReason::TooNarrow);
  CHECK(misses[1].evidence.frames_unoccluded == 1);
  CHECK(misses[1].width_px == Approx(0.002 / cam.gsd_m));
  CHECK(misses[2].reason == deck::MissReason::UnderThreshold);
  CHECK(misses[2].evidence.frames_whole == 1);
  CHECK(misses[2].evidence.best_score > 0.3);
  CHECK(misses[2].evidence.best_score < 0.99);
  CHECK(misses[2].kind == deck::CrackKind::Straight);
  CHECK(misses[2].length_m == Approx(6.0));
  const EpisodeMetrics m = t.snapshot(0, 0, false, false);
  CHECK(m.miss_reasons[size_t(deck::MissReason::NeverSeen)] == 1);
  CHECK(m.miss_reasons[size_t(deck::MissReason::TooNarrow)] == 1);
  CHECK(m.miss_reasons[size_t(deck::MissReason::UnderThreshold)] == 1);

  // A found crack is no miss.
  t.detection({detect::MatchKind::TrueCrack, 2, 0.0});
  CHECK(t.misses().size() == 2);
}

TEST_CASE("a close-up that shows a crack it did not confirm makes its miss rejected at close-up", "[env]") {
  const config::Settings s = test::smallSettings();
  const core::BridgeGeometry g = test::rectangleDeck(100, 60);
  const deck::Camera cam = deck::makeCamera(s.uav, s.camera);
  const deck::DeckModel model = deck::buildDeckModel(g, s.deck, cam.footprint_m);
  deck::GroundTruth truth;
  truth.cracks = {crackAt({47, 45}, 4.0, 0.05, 1), crackAt({67, 45}, 4.0, 0.05, 2)};  // a third of a pixel each
  const deck::DeckTexture tex = deck::renderDeckTexture(model, truth, cam.gsd_m, 9);
  const deck::FrameRenderer renderer(tex, cam, s.camera);
  MetricsTracker t;
  t.begin(2);
  t.trackMisses(truth.cracks, cam.gsd_m, s.camera.noise_sigma, s.detect.match_tolerance_m);
  core::Rng noise(4);
  deck::Frame f, closeup;
  for (double x : {50.0, 70.0}) {
    renderer.render(core::Vec2(x, 45), {}, core::Vec2::Zero(), noise, f);
    t.frame(f, f.occlusion, {}, [] { return std::vector<detect::Detection>{}; });
  }
  renderer.renderCloseUp(core::Vec2(43, 41), 128, cam.gsd_m / 3, {}, noise, closeup);  // 6.7 m square over the first
  t.closeUp(closeup, closeup.occlusion, 1.5);
  const std::vector<deck::MissRow> misses = t.misses();
  REQUIRE(misses.size() == 2);
  CHECK(misses[0].reason == deck::MissReason::RejectedAtCloseup);
  CHECK(misses[0].evidence.closeups == 1);
  CHECK(misses[1].reason == deck::MissReason::TooNarrow);  // no close-up of it
  const EpisodeMetrics m = t.snapshot(20.0, 0, false, false);
  CHECK(m.closeups == 1);
  CHECK(m.closeup_time_s == 1.5);
  CHECK(m.miss_reasons[size_t(deck::MissReason::RejectedAtCloseup)] == 1);
}

TEST_CASE("width figures take detections of real cracks wider than 2 px where they were seen", "[env]") {
  MetricsTracker t;
  t.begin(3);
  detect::Detection d;
  d.m_per_px = 0.1;
  d.width_m = 0.5;
  t.detection({detect::MatchKind::TrueCrack, 0, 0.0}, d, 0.4);  // 4 px: 25 % off
  d.width_m = 0.6;
  t.detection({detect::MatchKind::TrueCrack, 1, 0.0}, d, 0.4);  // 50 % off
  t.detection({detect::MatchKind::TrueCrack, 2, 0.0}, d, 0.15);  // 1.5 px: too narrow to measure
  d.m_per_px = 0.05;
  t.detection({detect::MatchKind::TrueCrack, 2, 0.0}, d, 0.15);  // the same crack in a close-up: 3 px
  t.detection({detect::MatchKind::Other, -1, 0.0}, d, 0.0);
  const EpisodeMetrics m = t.snapshot(0, 0, false, false);
  CHECK(m.widths_measured == 3);
  CHECK(m.width_error_sum == Approx(0.25 + 0.5 + 3.0));
  CHECK(m.widths_within_30pct == 1);
}
