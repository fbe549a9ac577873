#include "env/lawnmower.hpp"
#include "env/run_episode.hpp"
#include "fixture.hpp"

#include <catch2/catch.hpp>

using namespace shm;
using namespace shm::env;

TEST_CASE("runEpisode returns the path and the detections and a frame per step", "[env]") {
  const auto deck = test::rectangleDeck(100, 60);
  InspectionEnv env(test::smallSettings(), deck, test::laneTraffic(deck, 6), test::canny());
  LawnmowerPolicy mower(env);
  int frames = 0;
  const EpisodeResult r = runEpisode(env, mower, 21, [&](const InspectionEnv& e) {
    ++frames;
    CHECK(e.frame().image.width == 128);
  });
  CHECK(frames == r.metrics.steps + 1);
  CHECK(r.seed == 21);
  CHECK(long(r.cells.size()) == r.metrics.moves + 1);
  REQUIRE(r.path.size() == r.cells.size());
  CHECK(r.path.front().isApprox(core::Vec2(10, 10)));
  CHECK(long(r.detections.size()) == r.metrics.detections);
  const std::vector<deck::Detection> map = crackMapDetections(r.detections);
  REQUIRE(map.size() == r.detections.size());
  for (size_t i = 0; i < map.size(); ++i) {
    CHECK(map[i].outline.size() == 4);
    CHECK(map[i].label == detect::toString(r.detections[i].match.kind));
  }
}

TEST_CASE("Canny in the loop finds real cracks - each rewarded once", "[env]") {
  const auto deck = test::rectangleDeck(100, 60);
  config::Settings s = test::smallSettings();
  s.cracks.min_width_m = 0.3;  // wide enough for a 0.16 m GSD camera to see clearly
  s.cracks.max_width_m = 0.5;
  InspectionEnv env(s, deck, test::noTraffic(), test::canny());
  LawnmowerPolicy mower(env);
  int detected = 0, total = 0;
  for (std::uint64_t seed : {1, 2, 3}) {
    const EpisodeResult r = runEpisode(env, mower, seed);
    detected += r.metrics.cracks_detected;
    total += r.metrics.cracks_total;
    int true_hits = 0;
    for (const LoggedDetection& d : r.detections) true_hits += d.match.kind == detect::MatchKind::TrueCrack;
    CHECK(r.metrics.detections - r.metrics.false_detections == true_hits);
    CHECK(r.metrics.cracks_detected <= true_hits);
  }
  CHECK(total == 9);
  CHECK(detected >= 6);
}

TEST_CASE("the same seed gives the same lawnmower trajectory under traffic", "[env]") {
  const auto deck = test::rectangleDeck(100, 60);
  config::Settings s = test::smallSettings();
  s.env.pause_limit = 6;
  InspectionEnv env(s, deck, test::laneTraffic(deck, 16), test::canny());
  LawnmowerPolicy mower(env);
  const EpisodeResult a = runEpisode(env, mower, 33);
  const EpisodeResult b = runEpisode(env, mower, 33);
  CHECK(a.cells == b.cells);
  CHECK(a.metrics.total_reward == b.metrics.total_reward);
  CHECK(a.metrics.pauses == b.metrics.pauses);
  CHECK(a.metrics.detections == b.metrics.detections);
  CHECK(a.metrics.completion_time_s == b.metrics.completion_time_s);
}
