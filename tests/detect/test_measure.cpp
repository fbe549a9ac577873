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

TEST_CASE("the separate cracks of an area are its pieces; a plain deck has none", "[detect]") {
  deck::GroundTruth truth;
  truth.cracks.push_back(straightCrack(core::Vec2(30, 40), 0.4, 10.0, 0.3, 3));
  truth.cracks.push_back(straightCrack(core::Vec2(62, 58), 1.9, 8.0, 0.15, 4));
  const auto scene = renderScene(truth, 5);
  const detect::FrameGeometry where = detect::FrameGeometry::of(scene.frame);
  const std::vector<deck::PixelBox> frame{{0, 0, scene.frame.image.height, scene.frame.image.width}};
  const auto pieces = detect::crackPieces(scene.frame.image, &scene.frame.occlusion, where, frame, 2.0);
  REQUIRE(pieces.size() == 2);
  // Longest first, each round its own crack.
  CHECK((pieces[0].center - core::Vec2(30, 40)).norm() < 1.0);
  CHECK((pieces[1].center - core::Vec2(62, 58)).norm() < 1.0);
  // A crack tapers to its tips, whose faint ends fall under the contrast.
  CHECK(pieces[0].length > 0.75 * 10.0);
  CHECK(pieces[0].length < 1.1 * 10.0);
  CHECK(pieces[1].length > 0.75 * 8.0);
  CHECK(pieces[1].length < 1.1 * 8.0);
  // An area round one crack holds one piece; a plain deck none.
  const std::vector<deck::PixelBox> left{{0, 0, 512, 256}};
  CHECK(detect::crackPieces(scene.frame.image, &scene.frame.occlusion, where, left, 2.0).size() == 1);
  const auto plain = renderScene(deck::GroundTruth{}, 5);
  CHECK(detect::crackPieces(plain.frame.image, &plain.frame.occlusion, where, frame, 2.0).empty());
  // Joined when closer than the join distance.
  CHECK(detect::crackPieces(scene.frame.image, &scene.frame.occlusion, where, frame, 40.0).size() == 1);
}
