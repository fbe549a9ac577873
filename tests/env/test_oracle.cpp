#include "env/greedy.hpp"
#include "env/lawnmower.hpp"
#include "env/oracle.hpp"
#include "env/run_episode.hpp"
#include "fixture.hpp"

#include <catch2/catch.hpp>

#include <vector>

using namespace shm;
using namespace shm::env;

namespace {

// A forecast over `g` for `steps` steps with no traffic anywhere.
TrafficForecast freeForecast(const deck::Grid& g, long steps) {
  const std::vector<std::vector<std::uint8_t>> none(size_t(steps), std::vector<std::uint8_t>(size_t(g.count()), 0));
  return {0.5, none, none};
}

// Traffic over `cell` at steps [from, to): passing, or a vehicle standing there.
void busy(TrafficForecast& f, int cell, long from, long to, bool standing) {
  for (long k = from; k < to; ++k) {
    f.cells[size_t(k)][size_t(cell)] = 1;
    f.standing[size_t(k)][size_t(cell)] = standing;
  }
}

// The planner's survey with every surveyable cell unfinished, the UAV at `uav` at step 0.
OracleSurvey startAt(const deck::Grid& g, deck::Cell uav) {
  return {uav, 0, std::vector<char>(size_t(g.count()), 0), std::vector<char>(size_t(g.count()), 0)};
}

}  // namespace

TEST_CASE("the oracle's model: a cell is seen in a frame without traffic, or after two pauses with none standing", "[env]") {
  const deck::Grid g{10.0, 2, 1};
  TrafficForecast f = freeForecast(g, 50);
  CHECK(doneStep(f, 0, 3, 10) == 3);
  busy(f, 0, 0, 20, false);
  CHECK(doneStep(f, 0, 3, 10) == 5);  // passing traffic: two pauses
  busy(f, 0, 0, 8, true);
  CHECK(doneStep(f, 0, 3, 10) == 9);  // the vehicle stood until step 7: two frames without it
  CHECK(doneStep(f, 0, 3, 6) == -1);
  busy(f, 0, 0, 50, true);
  CHECK(doneStep(f, 0, 3, 10) == -1);
  CHECK(doneStep(f, 0, 60, 70) == 60);  // past the recording: taken as free
}

TEST_CASE("the oracle's search waits out traffic where it must and goes round it where that is sooner", "[env]") {
  const deck::Grid g{10.0, 4, 2};
  const std::vector<char> all(size_t(g.count()), 1);
  TrafficForecast f = freeForecast(g, 400);
  busy(f, g.index({1, 0}), 0, 300, true);   // a queue over (1, 0) for 150 s
  busy(f, g.index({3, 0}), 0, 11, false);   // traffic passing (3, 0) for 5.5 s
  const OracleWorld w{&g, &all, &all, &f, 2, 20};
  const OracleSearch r = oracleSearch(w, startAt(g, {0, 0}));
  // Over the queue: delta = 20 pauses and a skip.
  CHECK(r.ready[size_t(g.index({1, 0}))] == 22);
  CHECK_FALSE(r.finishes[size_t(g.index({1, 0}))]);
  // (2, 0) round the queue, over row 1: four moves.
  CHECK(r.ready[size_t(g.index({2, 0}))] == 8);
  CHECK(r.parent[size_t(g.index({2, 0}))] == g.index({2, 1}));
  // (3, 0) reached at step 10, a step before the traffic has passed: done after one pause.
  CHECK(r.ready[size_t(g.index({3, 0}))] == 11);
  CHECK(r.finishes[size_t(g.index({3, 0}))]);
  // Candidates: cells done on arrival by step, then the skip.
  const std::vector<int> c = oracleCandidates(w, startAt(g, {0, 0}), r);
  CHECK(c.front() == g.index({0, 1}));
  CHECK(c.back() == g.index({1, 0}));
  // Later the queue has gone: arrived at step 300 the cell is done at once.
  OracleSurvey later = startAt(g, {0, 0});
  later.step = 298;
  CHECK(oracleSearch(w, later).ready[size_t(g.index({1, 0}))] == 300);
}

TEST_CASE("flying a planned way completes free cells, queues a skipped one and gives up a queued one", "[env]") {
  const deck::Grid g{10.0, 3, 1};
  const std::vector<char> all(size_t(g.count()), 1);
  TrafficForecast f = freeForecast(g, 100);
  busy(f, 1, 0, 100, true);
  const OracleWorld w{&g, &all, &all, &f, 2, 5};
  OracleSurvey s = startAt(g, {0, 0});
  s.done[0] = 1;
  OracleSearch r = oracleSearch(w, s);
  OracleSurvey after = oracleFly(w, s, r, 2);
  CHECK(after.uav == deck::Cell{2, 0});
  CHECK(after.step == 2 + 5 + 2);  // a move, delta pauses over cell 1, a move
  CHECK(after.queued[1]);
  CHECK_FALSE(after.done[1]);
  CHECK(after.done[2]);
  // Back over cell 1, still under traffic: its second skip gives it up.
  r = oracleSearch(w, after);
  const OracleSurvey back = oracleFly(w, after, r, 1);
  CHECK(back.done[1]);
  CHECK_FALSE(back.queued[1]);
  CHECK(oracleRollout(w, after).given_up == 1);
}

TEST_CASE("the oracle's rollouts choose the order the earliest-first rule gets wrong", "[env]") {
  // A corridor of five cells, the UAV in the middle. The right-hand cells get traffic from step 10
  // to 300: the nearest-first rule (left first, by grid index) comes back to them too late.
  const deck::Grid g{10.0, 5, 1};
  const std::vector<char> all(size_t(g.count()), 1);
  TrafficForecast f = freeForecast(g, 400);
  busy(f, 3, 10, 300, true);
  busy(f, 4, 10, 300, true);
  const OracleWorld w{&g, &all, &all, &f, 2, 400};
  OracleSurvey s = startAt(g, {2, 0});
  s.done[2] = 1;
  const OracleSearch r = oracleSearch(w, s);
  CHECK(oracleCandidates(w, s, r).front() == 1);
  CHECK(oraclePath(w, s, 1).back() == deck::Cell{1, 0});  // one candidate: the rule itself
  const std::vector<deck::Cell> way = oraclePath(w, s, 4);
  CHECK(way == std::vector<deck::Cell>{{2, 0}, {3, 0}});
  CHECK(oracleRollout(w, oracleFly(w, s, r, 3)).finish_step == 12);  // six moves: right twice, then left four times
  CHECK(oracleRollout(w, oracleFly(w, s, r, 1)).finish_step > 300);
}

TEST_CASE("the oracle records the episode's traffic, meets it exactly and beats greedy behind a parked truck", "[env]") {
  const auto deck = test::rectangleDeck(100, 60);
  config::Settings s = test::smallSettings();
  s.env.pause_limit = 40;
  s.env.oracle_horizon_s = 60.0;
  const auto parked = [](std::uint64_t) { return std::make_unique<test::ParkedTraffic>(core::Vec2(30, 10), 10.0); };
  InspectionEnv a(s, deck, parked, test::canny()), b(s, deck, parked, test::canny());
  OraclePolicy oracle(a);
  GreedyPolicy greedy(b);
  CHECK_THROWS_AS(runEpisode(a, oracle, 3), core::Error);  // not prepared
  oracle.prepare(3);
  CHECK(oracle.forecast().cells.size() == 120);
  CHECK(oracle.forecast().busy(0, a.deck().grid.index(a.deck().grid.cellOf(core::Vec2(30, 10)))));
  const EpisodeResult o = runEpisode(a, oracle, 3), gr = runEpisode(b, greedy, 3);
  CHECK(o.metrics.completed);
  CHECK(oracle.forecastMisses() == 0);
  CHECK(o.metrics.pauses == 0);
  CHECK(o.metrics.completion_time_s <= gr.metrics.completion_time_s);
  CHECK(o.metrics.completion_time_s >= o.lower_bound_s);
  // The same deck and cracks as without the forecast: reset draws the episode the same way.
  CHECK(o.metrics.cracks_total == gr.metrics.cracks_total);
}

TEST_CASE("the survey's lower bound is a move per cell left: the lawnmower's time on a free deck", "[env]") {
  const auto deck = test::rectangleDeck(100, 60);
  InspectionEnv env(test::smallSettings(), deck, test::noTraffic(), test::canny());
  LawnmowerPolicy mower(env);
  const EpisodeResult r = runEpisode(env, mower, 4);
  CHECK(r.metrics.completed);
  CHECK(r.lower_bound_s == Approx(double(env.deck().surveyableCount() - 1) * 1.0));  // 20 m at 20 m/s
  CHECK(r.metrics.completion_time_s == Approx(r.lower_bound_s));
}
