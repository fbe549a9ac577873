#include "env/lawnmower.hpp"
#include "env/run_episode.hpp"
#include "fixture.hpp"

#include <catch2/catch.hpp>

using namespace shm;
using namespace shm::env;

TEST_CASE("serpentine order visits every surveyable cell - neighbours in turn on a rectangle", "[env]") {
  const deck::DeckModel m = deck::buildDeckModel(test::rectangleDeck(100, 60), {}, 20.0);
  const std::vector<deck::Cell> order = serpentineOrder(m);
  REQUIRE(order.size() == 15);
  CHECK(order.front() == m.base);
  CHECK(order[4] == deck::Cell{4, 0});
  CHECK(order[5] == deck::Cell{4, 1});
  CHECK(order[9] == deck::Cell{0, 1});
  CHECK(order.back() == deck::Cell{4, 2});
  for (size_t i = 1; i < order.size(); ++i)
    CHECK(std::abs(order[i].col - order[i - 1].col) + std::abs(order[i].row - order[i - 1].row) == 1);
}

TEST_CASE("shortest paths go round cells the UAV may not fly over", "[env]") {
  const deck::Grid g{10.0, 4, 3};
  std::vector<char> fly(12, 1);
  fly[size_t(g.index({1, 0}))] = fly[size_t(g.index({1, 1}))] = 0;  // a wall with a gap at the top
  const auto p = shortestPath(g, fly, {0, 0}, {2, 0});
  REQUIRE(p.size() == 7);
  CHECK(p.front() == deck::Cell{0, 0});
  CHECK(p[3] == deck::Cell{1, 2});
  CHECK(p.back() == deck::Cell{2, 0});
  fly[size_t(g.index({1, 2}))] = 0;
  CHECK(shortestPath(g, fly, {0, 0}, {2, 0}).empty());
  CHECK(shortestPath(g, fly, {0, 0}, {0, 0}).size() == 1);
}

TEST_CASE("without traffic the lawnmower completes a rectangle in exactly n - 1 moves", "[env]") {
  const auto deck = test::rectangleDeck(100, 60);
  InspectionEnv env(test::smallSettings(), deck, test::noTraffic(), test::canny());
  LawnmowerPolicy mower(env);
  const EpisodeResult r = runEpisode(env, mower, 4);
  CHECK(r.metrics.completed);
  CHECK(r.metrics.moves == env.deck().surveyableCount() - 1);
  CHECK(r.metrics.steps == r.metrics.moves);
  CHECK(r.metrics.pauses == 0);
  CHECK(r.metrics.revisits == 0);
  CHECK(r.metrics.coverage >= 0.98);
  CHECK(r.metrics.completion_time_s == Approx(14.0));  // 14 moves of 1 s
  // 14 new locations, the end bonus and the cracks the detector logged.
  CHECK(r.metrics.total_reward == Approx(14 * 4 + 20 + 10 * r.metrics.detections));
}

TEST_CASE("a cell blocked past delta pauses is skipped - then revisited and completed", "[env]") {
  const auto deck = test::rectangleDeck(100, 60);
  config::Settings s = test::smallSettings();
  s.env.pause_limit = 10;
  // A truck parked in cell (1, 0), the sweep's second cell, for 8 s: the UAV arrives at 1 s,
  // pauses 10 times (5 s), skips it, and finds it clear when it comes back after the sweep.
  InspectionEnv env(s, deck,
                    [](std::uint64_t) { return std::make_unique<test::ParkedTraffic>(core::Vec2(30, 10), 8.0); },
                    test::canny());
  LawnmowerPolicy mower(env);
  std::vector<deck::Cell> after_skip;
  const EpisodeResult r = runEpisode(env, mower, 6, [&](const InspectionEnv& e) {
    if (e.metrics().skips > 0 && e.lastStep().control.action != Action::Pause) after_skip.push_back(e.state().uav);
  });
  CHECK(r.metrics.completed);
  CHECK(r.metrics.skips == 1);
  CHECK(r.metrics.forced_pauses == 10);
  CHECK(r.metrics.pauses == 10);
  CHECK(r.metrics.revisits >= 1);
  REQUIRE_FALSE(after_skip.empty());
  CHECK(after_skip.back() == deck::Cell{1, 0});  // the survey ends on the skipped cell
  CHECK(env.state().revisit_queue.empty());
  // 14 sweep moves, then back from (4, 2) to (1, 0): 3 + 2 moves.
  CHECK(r.metrics.moves == 14 + 5);
}

TEST_CASE("pauses and completion time grow with traffic density", "[env]") {
  const auto deck = test::rectangleDeck(100, 60);
  config::Settings s = test::smallSettings();
  s.env.max_steps = 3000;
  std::vector<EpisodeMetrics> by_density;
  for (int vehicles : {0, 6, 24}) {
    InspectionEnv env(s, deck, test::laneTraffic(deck, vehicles), test::canny());
    LawnmowerPolicy mower(env);
    by_density.push_back(runEpisode(env, mower, 8).metrics);
  }
  for (const EpisodeMetrics& m : by_density) {
    CHECK(m.completed);
    CHECK(m.coverage >= 0.98);
  }
  CHECK(by_density[0].pauses == 0);
  CHECK(by_density[1].pauses > by_density[0].pauses);
  CHECK(by_density[2].pauses > by_density[1].pauses);
  CHECK(by_density[1].completion_time_s > by_density[0].completion_time_s);
  CHECK(by_density[2].completion_time_s > by_density[1].completion_time_s);
  CHECK(by_density[2].mean_vehicles_on_deck > by_density[1].mean_vehicles_on_deck);
  CHECK(by_density[2].mean_occupancy > by_density[1].mean_occupancy);
}

TEST_CASE("the random policy takes far longer than the lawnmower", "[env]") {
  const auto deck = test::rectangleDeck(100, 60);
  config::Settings s = test::smallSettings();
  s.env.max_steps = 3000;
  InspectionEnv env(s, deck, test::noTraffic(), test::canny());
  LawnmowerPolicy mower(env);
  rl::RandomPolicy random;
  double mower_time = 0, random_time = 0;
  int random_done = 0;
  for (std::uint64_t seed : {1, 2, 3}) {
    mower_time += runEpisode(env, mower, seed).metrics.completion_time_s;
    const EpisodeMetrics m = runEpisode(env, random, seed).metrics;
    random_time += m.completion_time_s;
    random_done += m.completed;
  }
  CHECK(random_time > 3.0 * mower_time);
  CHECK(random_done >= 1);
}

TEST_CASE("a cell still blocked on its revisit is given up - the survey ends without it", "[env]") {
  const auto deck = test::rectangleDeck(100, 60);
  config::Settings s = test::smallSettings();
  s.env.pause_limit = 10;
  // A truck that never leaves cell (1, 0): skipped on the sweep, waited for again on the revisit,
  // then given up (rules.hpp): the episode completes instead of running to env.max_steps.
  InspectionEnv env(s, deck,
                    [](std::uint64_t) { return std::make_unique<test::ParkedTraffic>(core::Vec2(30, 10), 1e9); },
                    test::canny());
  LawnmowerPolicy mower(env);
  const EpisodeResult r = runEpisode(env, mower, 6);
  const size_t blocked = size_t(env.deck().grid.index({1, 0}));
  CHECK(r.metrics.completed);
  CHECK_FALSE(r.metrics.truncated);
  CHECK(r.metrics.skips == 2);
  CHECK(r.metrics.pauses == 20);  // delta on the sweep, delta again on the revisit
  CHECK(env.state().given_up[blocked]);
  CHECK_FALSE(env.state().complete[blocked]);
  CHECK_FALSE(env.state().queued[blocked]);
  CHECK(env.state().revisit_queue.empty());
  CHECK(r.metrics.cells_given_up == 1);
  CHECK(r.metrics.cells_revisited == 0);
}

TEST_CASE("a cell skipped and completed on its revisit is marked revisited", "[env]") {
  const auto deck = test::rectangleDeck(100, 60);
  config::Settings s = test::smallSettings();
  s.env.pause_limit = 10;
  InspectionEnv env(s, deck,
                    [](std::uint64_t) { return std::make_unique<test::ParkedTraffic>(core::Vec2(30, 10), 8.0); },
                    test::canny());
  LawnmowerPolicy mower(env);
  const EpisodeResult r = runEpisode(env, mower, 6);
  CHECK(r.metrics.completed);
  const size_t cell = size_t(env.deck().grid.index({1, 0}));
  CHECK(env.state().revisited[cell]);
  CHECK(std::count(env.state().revisited.begin(), env.state().revisited.end(), 1) == 1);
  CHECK(r.metrics.cells_revisited == 1);
  CHECK(r.metrics.cells_given_up == 0);
}
