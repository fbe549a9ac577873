#include <catch2/catch.hpp>

#include "core/error.hpp"
#include "gridworld.hpp"
#include "rl/collector.hpp"

#include <cmath>

using namespace shm;
using namespace shm::rl;

TEST_CASE("the collector fills the buffer across episodes and bootstraps truncated ones", "[rl]") {
  test::Gridworld env;
  core::Rng init(1);
  ActorCritic<float> model(env.observationSize(), env.numActions(), {16}, init);
  rl::PpoConfig cfg;
  Collector col(2);
  col.restore(env);
  RolloutBuffer buf(400, env.observationSize(), env.numActions());
  core::Rng rng(3);
  col.collect(env, model, buf, cfg, rng);
  REQUIRE(buf.finished());
  CHECK(col.steps() == 400);
  REQUIRE(col.episodesFinished() > 3);
  int ends = 0;
  for (bool e : buf.episodeEnds()) ends += e ? 1 : 0;
  CHECK(ends == col.episodesFinished());
  long len = 0;
  for (const EpisodeRecord& e : col.recent()) {
    CHECK(e.length <= test::Gridworld::kLimit);
    CHECK(e.info.at("steps") == e.length);
    len += e.length;
  }
  CHECK(len <= 400);
  CHECK(col.meanLength() == Approx(double(len) / double(col.recent().size())));
  CHECK(col.meanInfo("steps") == Approx(col.meanLength()));
  CHECK(std::isnan(col.meanInfo("absent")));
  // A truncated step (reward -1 at an episode end; the goal gives +19) bootstraps from V(s_final), so its
  // advantage is not the terminal r - V(s).
  int truncated = 0;
  for (int j = 0; j < buf.size(); ++j)
    if (buf.episodeEnds()[std::size_t(j)] && buf.rewards()[j] < 0) {
      ++truncated;
      CHECK(buf.advantages()[j] != Approx(buf.rewards()[j] - buf.values()[j]).margin(1e-6));
    }
  CHECK(truncated > 0);
}

TEST_CASE("collector state round-trips, and restore replays the unfinished episode exactly", "[rl]") {
  test::Gridworld env;
  core::Rng init(4);
  ActorCritic<float> model(env.observationSize(), env.numActions(), {16}, init);
  rl::PpoConfig cfg;
  Collector a(5);
  a.restore(env);
  RolloutBuffer buf(37, env.observationSize(), env.numActions());  // 37 steps: ends mid-episode
  core::Rng r1(6);
  a.collect(env, model, buf, cfg, r1);
  Collector b(0);
  b.loadState(a.saveState());
  CHECK(b.saveState() == a.saveState());

  // Continue a directly, and b on a fresh env after restore(): both must see the same steps.
  core::Rng r2(7), r3(7);
  RolloutBuffer ba(50, env.observationSize(), env.numActions()), bb(50, env.observationSize(), env.numActions());
  a.collect(env, model, ba, cfg, r2);
  test::Gridworld fresh;
  b.restore(fresh);
  b.collect(fresh, model, bb, cfg, r3);
  CHECK(ba.observations() == bb.observations());
  CHECK(ba.actions() == bb.actions());
  CHECK(ba.returns() == bb.returns());
  CHECK(a.saveState() == b.saveState());

  std::string bad = a.saveState();
  CHECK_THROWS_AS(b.loadState(bad.substr(0, bad.size() - 3)), core::Error);
  CHECK_THROWS_AS(b.loadState(bad + "x"), core::Error);
  Collector c(8);
  CHECK_THROWS_AS(c.collect(env, model, ba, cfg, r2), core::Error);  // no restore() yet
}
