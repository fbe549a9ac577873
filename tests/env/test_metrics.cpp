#include "env/metrics.hpp"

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
