#include <catch2/catch.hpp>

#include "core/error.hpp"
#include "gridworld.hpp"
#include "train_fixture.hpp"
#include "twin_group.hpp"
#include "rl/collector.hpp"
#include "rl/ppo.hpp"

using namespace shm;
using namespace shm::rl;

namespace {

rl::PpoConfig smallConfig() {
  rl::PpoConfig cfg = test::smallPpoConfig();
  cfg.buffer = 128;
  cfg.epochs = 3;
  return cfg;
}

// One rollout of the gridworld under the initial policy of `ppo`.
RolloutBuffer rollout(Ppo& ppo, test::Gridworld& env) {
  Collector col(9);
  col.restore(env);
  RolloutBuffer buf(ppo.config().buffer, env.observationSize(), env.numActions());
  core::Rng rng(10);
  col.collect(env, ppo.model(), buf, ppo.config(), rng);
  return buf;
}

}  // namespace

TEST_CASE("a PPO update takes epochs x minibatches Adam steps and reports SB3's diagnostics", "[rl]") {
  test::Gridworld env;
  Ppo ppo(env.observationSize(), env.numActions(), smallConfig(), 1);
  const RolloutBuffer buf = rollout(ppo, env);
  const nn::Vec<float> before = ppo.model().flatParams();
  const UpdateStats st = ppo.update(buf, 0, 1e-3);
  CHECK(st.epochs == 3);
  CHECK(st.minibatches == 3 * 4);
  CHECK(ppo.optimizer().state().step == 12);
  CHECK(ppo.model().flatParams() != before);
  CHECK(st.approx_kl >= 0);
  CHECK(st.clip_fraction >= 0);
  CHECK(st.clip_fraction <= 1);
  CHECK(st.value_loss > 0);
  CHECK(st.entropy_loss < 0);          // -entropy of a nearly uniform policy
  CHECK(st.entropy_loss > -std::log(5.0) - 1e-6);
  CHECK(st.grad_norm > 0);
  CHECK(st.learning_rate == 1e-3);
}

TEST_CASE("the same seed gives the same update; the gradient hook sees and can change the flat gradient", "[rl]") {
  test::Gridworld env;
  Ppo a(env.observationSize(), env.numActions(), smallConfig(), 2), b(env.observationSize(), env.numActions(), smallConfig(), 2);
  const RolloutBuffer buf = rollout(a, env);
  a.update(buf, 5, 1e-3);
  b.update(buf, 5, 1e-3);
  CHECK(a.model().flatParams() == b.model().flatParams());

  Ppo c(env.observationSize(), env.numActions(), smallConfig(), 2);
  const nn::Vec<float> before = c.model().flatParams();
  int calls = 0;
  c.setGradientHook([&](Eigen::VectorXf& g) {
    CHECK(g.size() == c.model().numParams());
    ++calls;
    g.setZero();  // an all-reduce that cancels everything: Adam then moves nothing
  });
  const UpdateStats st = c.update(buf, 5, 1e-3);
  CHECK(calls == st.minibatches);
  CHECK(c.model().flatParams() == before);
}

TEST_CASE("target KL stops an update early; the learning rate anneals linearly", "[rl]") {
  test::Gridworld env;
  rl::PpoConfig cfg = smallConfig();
  cfg.target_kl = 1e-6;
  cfg.epochs = 10;
  Ppo ppo(env.observationSize(), env.numActions(), cfg, 3);
  const RolloutBuffer buf = rollout(ppo, env);
  const UpdateStats st = ppo.update(buf, 0, 0.05);  // a large step overshoots the tiny KL target at once
  CHECK(st.early_stopped);
  CHECK(st.epochs < 10);
  CHECK(st.minibatches < 40);

  CHECK(ppo.learningRate(3, 10) == cfg.learning_rate);
  cfg.anneal_lr = true;
  Ppo annealed(env.observationSize(), env.numActions(), cfg, 3);
  CHECK(annealed.learningRate(0, 4) == Approx(cfg.learning_rate));
  CHECK(annealed.learningRate(3, 4) == Approx(cfg.learning_rate / 4));
  CHECK_THROWS_AS(ppo.update(RolloutBuffer(4, 25, 5), 0, 1e-3), core::Error);
}

using test::TwinGroup;

TEST_CASE("over a group the advantage statistics and the KL are the group's; twin ranks update like one", "[rl]") {
  test::Gridworld env;
  rl::PpoConfig cfg = smallConfig();
  cfg.target_kl = 10;  // checked against the group's KL, never reached here
  Ppo plain(env.observationSize(), env.numActions(), cfg, 3), twin(env.observationSize(), env.numActions(), cfg, 3);
  const RolloutBuffer buf = rollout(plain, env);
  TwinGroup group;
  twin.setCollective(&group);
  twin.setGradientHook([&](Eigen::VectorXf& g) {
    group.allreduceSum(std::span<float>(g.data(), std::size_t(g.size())));
    g /= 2.0f;
  });
  const UpdateStats p = plain.update(buf, 0, 1e-3);
  const UpdateStats t = twin.update(buf, 0, 1e-3);
  CHECK(group.double_sums == 2 * t.minibatches);  // advantage statistics and KL per minibatch
  CHECK(t.minibatches == p.minibatches);
  CHECK(t.approx_kl == Approx(p.approx_kl).epsilon(1e-3));
  // The statistics are summed in double over the group, the plain path in float: equal to rounding.
  CHECK((twin.model().flatParams() - plain.model().flatParams()).cwiseAbs().maxCoeff() < 1e-4f);
}
