#include "env/greedy.hpp"
#include "env/lawnmower.hpp"
#include "env/run_episode.hpp"
#include "fixture.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdint>
#include <vector>

using namespace shm;
using namespace shm::env;

namespace {

// The state of a survey on `g` with the UAV at `uav` and every cell complete or none, no cell
// queued, given up, occupied or with a vehicle standing.
EpisodeState surveyState(const deck::Grid& g, deck::Cell uav, bool complete) {
  EpisodeState s;
  const size_t n = size_t(g.count());
  s.complete.assign(n, complete ? 1 : 0);
  s.queued = s.given_up = std::vector<char>(n, 0);
  s.traffic = s.standing = std::vector<std::uint8_t>(n, 0);
  s.uav = uav;
  return s;
}

/// A rule flying a rectangle without traffic completes it in n - 1 moves and no pause.
template <typename Rule>
void checkFreeRectangle() {
  const auto deck = test::rectangleDeck(100, 60);
  InspectionEnv env(test::smallSettings(), deck, test::noTraffic(), test::canny());
  Rule rule(env);
  const EpisodeResult r = runEpisode(env, rule, 4);
  CHECK(r.metrics.completed);
  CHECK(r.metrics.moves == env.deck().surveyableCount() - 1);
  CHECK(r.metrics.pauses == 0);
}

}  // namespace

TEST_CASE("without traffic greedy completes a rectangle in n - 1 moves", "[env]") {
  checkFreeRectangle<GreedyPolicy>();
}

TEST_CASE("greedy never enters a cell with traffic while a free unfinished one exists", "[env]") {
  const auto deck = test::rectangleDeck(100, 60);
  config::Settings s = test::smallSettings();
  s.env.pause_limit = 20;
  InspectionEnv env(s, deck, test::laneTraffic(deck, 6), test::canny());
  GreedyPolicy greedy(env);
  core::Rng rng(1);
  const deck::Grid& g = env.deck().grid;
  int busy_left = 0;  // steps at which some unfinished cell had traffic
  rl::Observation obs = env.reset(9);
  while (!env.done()) {
    const EpisodeState& st = env.state();
    bool free_left = false, busy = false;
    for (int i = 0; i < g.count(); ++i) {
      const size_t k = size_t(i);
      if (!env.deck().surveyable[k] || st.complete[k] || st.given_up[k] || g.cell(i) == st.uav) continue;
      free_left = free_left || !st.traffic[k];
      busy = busy || st.traffic[k];
    }
    busy_left += busy;
    const int a = greedy.act(obs, env.actionMask(), rng);
    if (actionOf(a) != Action::Pause) {
      const size_t to = size_t(g.index(target(st.uav, actionOf(a))));
      CHECK_FALSE((st.traffic[to] && !st.complete[to] && !st.given_up[to] && free_left));
    }
    obs = env.step(a).observation;
  }
  CHECK(env.state().completed);
  CHECK(busy_left > 0);  // the rule had something to avoid
}

TEST_CASE("greedy waits less than the lawnmower behind a standing vehicle", "[env]") {
  const auto deck = test::rectangleDeck(100, 60);
  config::Settings s = test::smallSettings();
  s.env.pause_limit = 40;
  // A truck in the sweep's second cell for 10 s: the lawnmower waits there, greedy flies elsewhere
  // and comes back once it has gone.
  const auto parked = [](std::uint64_t) { return std::make_unique<test::ParkedTraffic>(core::Vec2(30, 10), 10.0); };
  InspectionEnv a(s, deck, parked, test::canny()), b(s, deck, parked, test::canny());
  LawnmowerPolicy mower(a);
  GreedyPolicy greedy(b);
  const EpisodeResult m = runEpisode(a, mower, 3), gr = runEpisode(b, greedy, 3);
  CHECK(m.metrics.completed);
  CHECK(gr.metrics.completed);
  CHECK(gr.metrics.pauses == 0);
  CHECK(gr.metrics.completion_time_s < m.metrics.completion_time_s);
}

TEST_CASE("the way to work leads to the nearest unfinished cell where no vehicle stands, queued ones last", "[env]") {
  const deck::Grid g{10.0, 4, 3};
  const std::vector<char> all(size_t(g.count()), 1);
  EpisodeState s = surveyState(g, {1, 1}, false);
  const auto at = [&](deck::Cell c) { return size_t(g.index(c)); };
  // Four neighbours at distance 1: the lowest grid index, (1, 0), wins, moving traffic or not.
  s.traffic[at({1, 0})] = 1;
  CHECK(wayToWork(g, all, all, s) == std::vector<deck::Cell>{{1, 1}, {1, 0}});
  // A vehicle standing there sends the way to the next neighbour.
  s.standing[at({1, 0})] = 1;
  CHECK(wayToWork(g, all, all, s) == std::vector<deck::Cell>{{1, 1}, {0, 1}});
  // Done and given-up cells are no work; a queued one waits while any other is left.
  s.complete[at({1, 0})] = s.given_up[at({0, 1})] = 1;
  s.queued[at({2, 1})] = 1;
  CHECK(wayToWork(g, all, all, s) == std::vector<deck::Cell>{{1, 1}, {1, 2}});
  std::fill(s.complete.begin(), s.complete.end(), 1);
  s.complete[at({2, 1})] = 0;
  CHECK(wayToWork(g, all, all, s) == std::vector<deck::Cell>{{1, 1}, {2, 1}});
  // A way goes round unflyable cells; none when no unfinished cell can be reached.
  s.complete[at({2, 1})] = 1;
  s.complete[at({3, 1})] = 0;
  std::vector<char> flyable = all;
  flyable[at({2, 1})] = 0;
  CHECK(wayToWork(g, flyable, all, s).size() == 5);
  flyable[at({3, 0})] = flyable[at({3, 2})] = 0;
  CHECK(wayToWork(g, flyable, all, s).empty());
}

TEST_CASE("the way to work goes round a standing queue to free work and over it to the queue's cells", "[env]") {
  const deck::Grid g{10.0, 4, 3};
  const std::vector<char> all(size_t(g.count()), 1);
  EpisodeState s = surveyState(g, {0, 1}, true);
  const auto at = [&](deck::Cell c) { return size_t(g.index(c)); };
  // Left to do: (1, 1) under a standing queue, (2, 1) with traffic passing and (3, 1) free.
  for (const deck::Cell c : {deck::Cell{1, 1}, {2, 1}, {3, 1}}) s.complete[at(c)] = 0;
  s.traffic[at({1, 1})] = s.traffic[at({2, 1})] = s.standing[at({1, 1})] = 1;
  // The passing traffic does not hold the way; the queue is flown round.
  const std::vector<deck::Cell> round = wayToWork(g, all, all, s);
  CHECK(round.size() == 5);
  CHECK(round.back() == deck::Cell{2, 1});
  CHECK(std::find(round.begin(), round.end(), deck::Cell{1, 1}) == round.end());
  // Greedy, which tells traffic only, goes for the free cell instead.
  CHECK(greedyPath(g, all, all, s).back() == deck::Cell{3, 1});
  // Only the queue's cell left: the way leads straight to it.
  s.complete[at({2, 1})] = s.complete[at({3, 1})] = 1;
  CHECK(wayToWork(g, all, all, s) == std::vector<deck::Cell>{{0, 1}, {1, 1}});
}

TEST_CASE("greedy's way: the nearest free cell round traffic, then occupied ones straight, queued ones last", "[env]") {
  const deck::Grid g{10.0, 4, 3};
  const std::vector<char> all(size_t(g.count()), 1);
  EpisodeState s = surveyState(g, {0, 1}, true);
  const auto at = [&](deck::Cell c) { return size_t(g.index(c)); };
  // Left to do: (1, 1) with traffic and (2, 1) free. Greedy goes for the free one, round the other.
  s.complete[at({1, 1})] = s.complete[at({2, 1})] = 0;
  s.traffic[at({1, 1})] = 1;
  const std::vector<deck::Cell> round = greedyPath(g, all, all, s);
  CHECK(round.size() == 5);
  CHECK(round.back() == deck::Cell{2, 1});
  CHECK(std::find(round.begin(), round.end(), deck::Cell{1, 1}) == round.end());
  // With no way round, it flies over the occupied cell.
  std::vector<char> flyable = all;
  flyable[at({1, 0})] = flyable[at({1, 2})] = 0;
  CHECK(greedyPath(g, flyable, all, s) == std::vector<deck::Cell>{{0, 1}, {1, 1}, {2, 1}});
  // Only occupied work left: the nearest; a queued free cell comes after it.
  s.complete[at({2, 1})] = 1;
  s.complete[at({3, 2})] = 0;
  s.queued[at({3, 2})] = 1;
  CHECK(greedyPath(g, all, all, s) == std::vector<deck::Cell>{{0, 1}, {1, 1}});
  s.complete[at({1, 1})] = 1;
  CHECK(greedyPath(g, all, all, s).back() == deck::Cell{3, 2});
  s.complete[at({3, 2})] = 1;
  CHECK(greedyPath(g, all, all, s).empty());
}

TEST_CASE("without traffic queue-aware completes a rectangle in n - 1 moves", "[env]") {
  checkFreeRectangle<QueueAwarePolicy>();
}

TEST_CASE("behind a standing queue queue-aware flies round it to passing traffic, greedy into it", "[env]") {
  const deck::Grid g{10.0, 4, 3};
  const std::vector<char> all(size_t(g.count()), 1);
  EpisodeState s = surveyState(g, {0, 1}, true);
  const auto at = [&](deck::Cell c) { return size_t(g.index(c)); };
  // Left to do: (1, 1) under a standing queue next to the UAV, (2, 1) with traffic passing.
  s.complete[at({1, 1})] = s.complete[at({2, 1})] = 0;
  s.traffic[at({1, 1})] = s.traffic[at({2, 1})] = s.standing[at({1, 1})] = 1;
  const rl::ActionMask moves = {true, true, true, true, false};  // every move, no pause
  const std::vector<deck::Cell> rule = wayToWork(g, all, all, s), greedy = greedyPath(g, all, all, s);
  // Greedy sees traffic in both and takes the nearest: straight into the queue.
  CHECK(greedy == std::vector<deck::Cell>{{0, 1}, {1, 1}});
  CHECK(actionOf(firstMove(greedy, moves)) == Action::Right);
  // Queue-aware takes the passing traffic's cell, round the queue.
  CHECK(rule.back() == deck::Cell{2, 1});
  CHECK(std::find(rule.begin(), rule.end(), deck::Cell{1, 1}) == rule.end());
  CHECK(target({0, 1}, actionOf(firstMove(rule, moves))) != deck::Cell{1, 1});
  // Nowhere to go: a pause where the rule allows one, else the first allowed move.
  CHECK(actionOf(firstMove({{0, 1}}, {false, true, false, false, true})) == Action::Pause);
  CHECK(firstMove({{0, 1}}, {false, true, false, false, false}) == 1);
}
