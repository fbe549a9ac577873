#include "env/greedy.hpp"
#include "env/lawnmower.hpp"
#include "env/run_episode.hpp"
#include "fixture.hpp"

#include <catch2/catch.hpp>

using namespace shm;
using namespace shm::env;

TEST_CASE("without traffic greedy completes a rectangle in n - 1 moves", "[env]") {
  const auto deck = test::rectangleDeck(100, 60);
  InspectionEnv env(test::smallSettings(), deck, test::noTraffic(), test::canny());
  GreedyPolicy greedy(env);
  const EpisodeResult r = runEpisode(env, greedy, 4);
  CHECK(r.metrics.completed);
  CHECK(r.metrics.moves == env.deck().surveyableCount() - 1);
  CHECK(r.metrics.pauses == 0);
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
