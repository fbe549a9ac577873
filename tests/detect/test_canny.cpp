#include "detect/canny.hpp"
#include "detect/matching.hpp"
#include "scene.hpp"

#include <catch2/catch.hpp>

using namespace shm;
using detect::test::renderScene;
using detect::test::straightCrack;

TEST_CASE("Canny finds a rendered straight crack where it is", "[detect]") {
  deck::GroundTruth truth;
  truth.cracks.push_back(straightCrack(core::Vec2(40, 55), 0.4, 15.0, 0.6, 7));
  const auto scene = renderScene(truth, 11);
  const detect::CannyDetector canny(config::CannyConfig{});
  const auto found = canny.detect(scene.frame.image, &scene.frame.occlusion, detect::FrameGeometry::of(scene.frame));
  REQUIRE(!found.empty());
  const auto m = detect::matchDetections(found, scene.truth, {}, 2.0);
  CHECK(m.cracks_detected == 1);
  CHECK(m.false_detections == 0);
  // The best region lies on the crack and runs along it.
  const auto& best = found.front();
  CHECK(best.confidence >= 0.6);
  CHECK(deck::distanceTo(scene.truth.cracks[0], best.region.center) < 1.5);
  CHECK(std::abs(std::remainder(best.region.heading - 0.4, M_PI)) < 0.15);
  CHECK(best.region.length > 8.0);
  CHECK(best.crop.width > 0);
}

TEST_CASE("Canny rejects a flat concrete surface", "[detect]") {
  const auto scene = renderScene(deck::GroundTruth{}, 3);
  const detect::CannyDetector canny(config::CannyConfig{});
  CHECK(canny.detect(scene.frame.image, nullptr, detect::FrameGeometry::of(scene.frame)).empty());
  CHECK_FALSE(canny.classify(scene.frame.image).crack);
}

TEST_CASE("Canny ignores a crack hidden under the occlusion mask", "[detect]") {
  deck::GroundTruth truth;
  truth.cracks.push_back(straightCrack(core::Vec2(50, 50), 0.0, 10.0, 0.6, 5));
  auto scene = renderScene(truth, 4);
  const detect::CannyDetector canny(config::CannyConfig{});
  const auto where = detect::FrameGeometry::of(scene.frame);
  REQUIRE(!canny.detect(scene.frame.image, &scene.frame.occlusion, where).empty());
  // Mark the crack's neighbourhood (deck 43-57 m x 47-53 m) as hidden by a vehicle.
  for (int r = 0; r < scene.frame.occlusion.height; ++r)
    for (int c = 0; c < scene.frame.occlusion.width; ++c) {
      const core::Vec2 p = scene.frame.toDeck(r, c);
      if (p.x() > 43 && p.x() < 57 && p.y() > 47 && p.y() < 53) scene.frame.occlusion.at(r, c) = 1;
    }
  CHECK(canny.detect(scene.frame.image, &scene.frame.occlusion, where).empty());
}

TEST_CASE("Canny's edge evaluation: a bright line gives no candidate, a round blob no elongation", "[detect]") {
  deck::Image img(200, 200, 1, 150);
  for (int r = 98; r < 102; ++r)
    for (int c = 20; c < 180; ++c) img.at(r, c) = 230;  // bright paint line: its rims are not dark
  for (int r = 30; r < 60; ++r)
    for (int c = 30; c < 60; ++c)
      if ((r - 45) * (r - 45) + (c - 45) * (c - 45) < 36) img.at(r, c) = 60;  // small dark round stain
  const auto cands = detect::cannyCandidates(img, nullptr, config::CannyConfig{});
  REQUIRE(!cands.empty());
  for (const auto& c : cands) CHECK(c.score < 0.6);
  const bool sawLine = std::any_of(cands.begin(), cands.end(), [](const auto& c) { return c.length_px > 100; });
  const bool sawBlob = std::any_of(cands.begin(), cands.end(), [](const auto& c) { return c.length_px < 40 && c.elongation < 0.3; });
  CHECK_FALSE(sawLine);
  CHECK(sawBlob);
}

TEST_CASE("Canny keeps a crack that crosses a paint line apart from the line", "[detect]") {
  deck::Image img(200, 200, 1, 150);
  for (int r = 98; r < 102; ++r)
    for (int c = 0; c < 200; ++c) img.at(r, c) = 230;  // a paint line across the whole frame
  for (int r = 60; r < 140; ++r)
    for (int c = 99; c < 103; ++c)
      if (r < 98 || r >= 102) img.at(r, c) = 70;  // a 4 px dark crack running up to it and on
  const auto cands = detect::cannyCandidates(img, nullptr, config::CannyConfig{});
  REQUIRE(!cands.empty());
  const auto& best = cands.front();
  CHECK(best.score >= 0.6);
  CHECK(best.length_px < 100);  // the crack's own extent, not the frame-long line's
}

TEST_CASE("Canny reports a dark line as a crack", "[detect]") {
  deck::Image img(200, 200, 1, 150);
  for (int r = 99; r < 102; ++r)
    for (int c = 20; c < 180; ++c) img.at(r, c) = 40;
  const detect::CannyDetector canny(config::CannyConfig{});
  const auto v = canny.classify(img);
  CHECK(v.crack);
  CHECK(v.confidence > 0.8);
}

TEST_CASE("Canny sees no crack in the concrete between a paint line and the frame's border", "[detect]") {
  deck::Image img(200, 200, 1, 150);
  for (int r = 4; r < 6; ++r)
    for (int c = 0; c < 200; ++c) img.at(r, c) = 230;  // an edge line 4 px inside the top border
  for (int r = 0; r < 200; ++r)
    for (int c = 193; c < 195; ++c) img.at(r, c) = 230;  // and one 5 px inside the right border
  for (const auto& c : detect::cannyCandidates(img, nullptr, config::CannyConfig{})) CHECK(c.score < 0.6);
  // A dark crack as close to the border is still one.
  for (int r = 100; r < 103; ++r)
    for (int c = 20; c < 180; ++c) img.at(r, c) = 40;
  for (int r = 30; r < 170; ++r)
    for (int c = 3; c < 6; ++c) img.at(r, c) = 40;
  const auto cands = detect::cannyCandidates(img, nullptr, config::CannyConfig{});
  const auto kept = std::count_if(cands.begin(), cands.end(), [](const auto& c) { return c.score >= 0.6; });
  CHECK(kept == 2);
}

TEST_CASE("Canny's doubt pass scores, at lower edge thresholds, a crack the report pass scores under its threshold", "[detect]") {
  deck::GroundTruth truth;
  truth.cracks.push_back(straightCrack(core::Vec2(40, 55), 0.4, 15.0, 0.6, 7));
  const auto scene = renderScene(truth, 11);
  const detect::FrameGeometry where = detect::FrameGeometry::of(scene.frame);
  config::CannyConfig cfg;
  const auto all = detect::CannyDetector(cfg).candidates(scene.frame.image, &scene.frame.occlusion, where);
  REQUIRE(!all.empty());
  // A threshold just over the crack's score: not reported, but in doubt.
  cfg.score_threshold = all.front().confidence + 0.001;
  cfg.doubt_band = 0.05;
  const detect::CannyDetector canny(cfg);
  CHECK(canny.detect(scene.frame.image, &scene.frame.occlusion, where).empty());
  const auto d = canny.doubtful(scene.frame.image, &scene.frame.occlusion, where);
  REQUIRE(!d.empty());
  CHECK(deck::distanceTo(scene.truth.cracks[0], d[0].region.center) < 1.5);
  for (const auto& x : d) CHECK(x.confidence >= cfg.score_threshold - cfg.doubt_band);
  // Edges too faint for the report pass: with its hysteresis thresholds out of reach it has no
  // candidate, the doubt pass at a tenth of them still scores the crack.
  config::CannyConfig blind;
  blind.low_threshold = 400;
  blind.high_threshold = 1000;
  blind.doubt_edge_scale = 0.1;
  const detect::CannyDetector faint(blind);
  CHECK(faint.candidates(scene.frame.image, &scene.frame.occlusion, where).empty());
  const auto f = faint.doubtful(scene.frame.image, &scene.frame.occlusion, where);
  REQUIRE(!f.empty());
  CHECK(deck::distanceTo(scene.truth.cracks[0], f[0].region.center) < 1.5);
  cfg.doubt_band = 0.0;
  CHECK(detect::CannyDetector(cfg).doubtful(scene.frame.image, &scene.frame.occlusion, where).empty());
}
