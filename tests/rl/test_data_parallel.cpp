#include <catch2/catch.hpp>

#include "core/error.hpp"
#include "gridworld.hpp"
#include "rl/data_parallel.hpp"
#include "train_fixture.hpp"
#include "twin_group.hpp"

using namespace shm;
using namespace shm::rl;

namespace {

// A collector with a few finished gridworld episodes.
Collector played(Env& env) {
  const rl::PpoConfig cfg = test::smallPpoConfig();
  Ppo ppo(env.observationSize(), env.numActions(), cfg, 3);
  Collector col(3);
  col.restore(env);
  RolloutBuffer buf(cfg.buffer, env.observationSize(), env.numActions());
  core::Rng rng(4);
  col.collect(env, ppo.model(), buf, cfg, rng);
  return col;
}

}  // namespace

TEST_CASE("alone, the data-parallel helper is the single-process run", "[rl]") {
  test::Gridworld env;
  const Collector col = played(env);
  const DataParallel alone(nullptr);
  CHECK(alone.root());
  CHECK(alone.size() == 1);
  UpdateLog log;
  log.stats.policy_loss = 0.5;
  alone.summarise(col, {"steps"}, log);
  CHECK(log.mean_reward == col.meanReward());
  CHECK(log.mean_length == col.meanLength());
  CHECK(log.info.at("steps") == col.meanInfo("steps"));
  CHECK(log.stats.policy_loss == 0.5);
  CHECK(alone.rootFlags<2>({true, false}) == std::array<bool, 2>{true, false});
  CHECK(alone.gatherStates(col) == std::vector<std::string>{col.saveState()});
}

TEST_CASE("over a group, figures are over all ranks and diverged parameters stop the run", "[rl]") {
  test::Gridworld env;
  const Collector col = played(env);
  const test::TwinGroup twins;
  const DataParallel group(&twins);
  UpdateLog log;
  log.stats.policy_loss = 0.5;
  group.summarise(col, {"steps"}, log);
  // Both twins hold the same episodes: the means are those of one, the losses averaged back to one's.
  CHECK(log.mean_reward == Approx(col.meanReward()));
  CHECK(log.info.at("steps") == Approx(col.meanInfo("steps")));
  CHECK(log.stats.policy_loss == Approx(0.5));
  CHECK(group.gatherStates(col).size() == 2);

  const rl::PpoConfig cfg = test::smallPpoConfig();
  Ppo ppo(env.observationSize(), env.numActions(), cfg, 3);
  const test::TwinGroup drifting(true);
  const DataParallel drifted(&drifting);
  drifted.join(ppo);  // the start's broadcast is the same parameters
  CHECK_NOTHROW(group.checkInSync(ppo.model(), 10));
  CHECK_THROWS_WITH(drifted.checkInSync(ppo.model(), 10), Catch::Contains("ranks diverged"));
}
