#include <catch2/catch.hpp>

#include "core/error.hpp"
#include "rl/policy.hpp"

using namespace shm;
using namespace shm::rl;

TEST_CASE("the random policy is uniform over the valid actions", "[rl]") {
  RandomPolicy p;
  core::Rng rng(5);
  const Observation obs = Observation::Zero(2);
  int counts[5] = {0, 0, 0, 0, 0};
  for (int i = 0; i < 20000; ++i) ++counts[p.act(obs, {true, false, true, false, true}, rng)];
  CHECK(counts[1] + counts[3] == 0);
  for (int a : {0, 2, 4}) CHECK(counts[a] / 20000.0 == Approx(1 / 3.0).margin(0.015));
  CHECK_THROWS_AS(p.act(obs, {false, false}, rng), core::Error);
}

TEST_CASE("the PPO policy is greedy by default and keeps its own copy of the networks", "[rl]") {
  core::Rng rng(6);
  ActorCritic<float> ac(4, 3, {8}, rng);
  PpoPolicy greedy(ac);
  const Observation obs = Observation::Constant(4, 0.5f);
  const int first = greedy.act(obs, {true, true, true}, rng);
  for (int i = 0; i < 20; ++i) CHECK(greedy.act(obs, {true, true, true}, rng) == first);
  ac.setFlatParams(nn::Vec<float>::Zero(ac.numParams()));  // the policy's copy is unaffected
  CHECK(greedy.model().flatParams() != ac.flatParams());
  PpoPolicy sampled(greedy.model(), false);
  CHECK(sampled.act(obs, {false, true, false}, rng) == 1);
}
