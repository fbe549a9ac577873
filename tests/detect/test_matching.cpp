#include "detect/matching.hpp"

#include <catch2/catch.hpp>

using namespace shm;
using core::Vec2;

namespace {

detect::Detection along(Vec2 a, Vec2 b, double width) {
  detect::Detection d;
  d.axis = {a, b};
  d.region = core::OrientedBox{0.5 * (a + b), (b - a).norm(), width, std::atan2(b.y() - a.y(), b.x() - a.x())};
  d.confidence = 0.8;
  return d;
}

}  // namespace

TEST_CASE("matching labels true cracks, false cracks, vehicles and the rest", "[detect]") {
  deck::GroundTruth truth;
  deck::Crack crack;
  crack.spine = {{Vec2(10, 10), Vec2(30, 10)}};
  truth.cracks.push_back(crack);
  deck::Crack far;
  far.spine = {{Vec2(80, 80), Vec2(90, 85)}};
  truth.cracks.push_back(far);
  deck::FalseCrack sealed;
  sealed.kind = deck::FalseKind::SealedCrack;
  sealed.lines = {{Vec2(10, 50), Vec2(30, 50)}};
  truth.false_cracks.push_back(sealed);
  const std::vector<core::OrientedBox> vehicles{{Vec2(60, 20), 4.5, 1.8, 0.0}};

  const std::vector<detect::Detection> dets{
      along(Vec2(12, 11.5), Vec2(25, 11.5), 1.0),  // 1.5 m off the crack, 1 m wide: gap 1 m
      along(Vec2(15, 51), Vec2(20, 51), 0.5),       // on the sealed crack
      along(Vec2(59, 20), Vec2(61, 20), 0.5),       // on the car
      along(Vec2(50, 70), Vec2(55, 70), 0.5),       // on nothing
      along(Vec2(12, 15), Vec2(25, 15), 0.5),       // 4.75 m from the crack: beyond the tolerance
  };
  const auto m = detect::matchDetections(dets, truth, vehicles, 2.0);
  REQUIRE(m.matches.size() == dets.size());
  CHECK(m.matches[0].kind == detect::MatchKind::TrueCrack);
  CHECK(m.matches[0].index == 0);
  CHECK(m.matches[0].distance_m == Approx(1.0));
  CHECK(m.matches[1].kind == detect::MatchKind::FalseCrack);
  CHECK(m.matches[2].kind == detect::MatchKind::Vehicle);
  CHECK(m.matches[3].kind == detect::MatchKind::Other);
  CHECK(m.matches[4].kind == detect::MatchKind::Other);
  CHECK(m.true_positives == 1);
  CHECK(m.false_detections == 4);
  CHECK(m.cracks_detected == 1);
  CHECK(m.crack_found == std::vector<char>{1, 0});
  CHECK(detect::toString(m.matches[2].kind) == "vehicle");
}

TEST_CASE("matching prefers a real crack over a false one nearby and counts a crack once", "[detect]") {
  deck::GroundTruth truth;
  deck::Crack crack;
  crack.spine = {{Vec2(0, 0), Vec2(20, 0)}};
  truth.cracks.push_back(crack);
  deck::FalseCrack shadow;
  shadow.lines = {{Vec2(0, 0.5), Vec2(20, 0.5)}};  // closer to the detections than the crack
  truth.false_cracks.push_back(shadow);
  const std::vector<detect::Detection> dets{along(Vec2(2, 0.8), Vec2(8, 0.8), 0.2), along(Vec2(12, 0.8), Vec2(18, 0.8), 0.2)};
  const auto m = detect::matchDetections(dets, truth, {}, 2.0);
  CHECK(m.matches[0].kind == detect::MatchKind::TrueCrack);
  CHECK(m.matches[1].kind == detect::MatchKind::TrueCrack);
  CHECK(m.true_positives == 2);
  CHECK(m.cracks_detected == 1);
}

TEST_CASE("distanceToRegion is zero when the region touches the line", "[detect]") {
  const auto d = along(Vec2(0, 0), Vec2(10, 0), 2.0);
  CHECK(detect::distanceToRegion(d, {Vec2(5, -3), Vec2(5, 3)}) == 0.0);
  CHECK(detect::distanceToRegion(d, {Vec2(0, 4), Vec2(10, 4)}) == Approx(3.0));
}
