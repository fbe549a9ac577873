#include "detect/canny.hpp"
#include "detect/matching.hpp"
#include "detect/measure.hpp"
#include "scene.hpp"

#include <catch2/catch.hpp>

using namespace shm;
using detect::test::renderScene;
using detect::test::straightCrack;

TEST_CASE("a detection's measured width and length follow the rendered crack's", "[detect]") {
  // Wider than 2 px at the paper's GSD (0.195 m): within 30 % of the true (widest) width.
  const double angle = GENERATE(0.0, 0.6, 1.3);
  const double width = GENERATE(0.45, 0.7, 1.0);
  const double length = 14.0;
  deck::GroundTruth truth;
  truth.cracks.push_back(straightCrack(core::Vec2(48, 52), angle, length, width, 3));
  const auto scene = renderScene(truth, 5);
  const detect::CannyDetector canny(config::CannyConfig{});
  const auto found = canny.detect(scene.frame.image, &scene.frame.occlusion, detect::FrameGeometry::of(scene.frame));
  REQUIRE(!found.empty());
  const auto m = detect::matchDetections(found, scene.truth, {}, 2.0);
  REQUIRE(m.matches.front().kind == detect::MatchKind::TrueCrack);
  const detect::Detection& d = found.front();
  INFO("angle " << angle << " width " << width << ": measured width " << d.width_m << " length " << d.length_m);
  CHECK(d.width_m == Approx(width).epsilon(0.3));
  CHECK(d.length_m == Approx(length).epsilon(0.2));
}

TEST_CASE("a wider crack measures wider", "[detect]") {
  const detect::CannyDetector canny(config::CannyConfig{});
  double last = 0.0;
  for (double width : {0.5, 0.75, 1.0}) {
    deck::GroundTruth truth;
    truth.cracks.push_back(straightCrack(core::Vec2(50, 50), 0.3, 12.0, width, 9));
    const auto scene = renderScene(truth, 4);
    const auto found = canny.detect(scene.frame.image, &scene.frame.occlusion, detect::FrameGeometry::of(scene.frame));
    REQUIRE(!found.empty());
    CHECK(found.front().width_m > last);
    last = found.front().width_m;
  }
}

TEST_CASE("a region without a dark core keeps its own extents", "[detect]") {
  const auto scene = renderScene(deck::GroundTruth{}, 2);
  const core::OrientedBox box{core::Vec2(50, 50), 6.0, 1.0, 0.0};
  const detect::CrackSize s = detect::measureCrack(scene.frame.image, nullptr, detect::FrameGeometry::of(scene.frame), box);
  CHECK(s.length_m == 6.0);
  CHECK(s.width_m == 1.0);
}
