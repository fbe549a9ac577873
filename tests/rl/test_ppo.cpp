#include <catch2/catch.hpp>

#include "core/error.hpp"
#include "gridworld.hpp"
#include "train_fixture.hpp"
#include "twin_group.hpp"
#include "rl/collector.hpp"
#include "rl/ppo.hpp"
#include "rl/ppo_loss.hpp"

#include <numeric>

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

TEST_CASE("the kickstarting weight falls linearly from kickstart_coef to 0 at kickstart_steps", "[rl]") {
  rl::PpoConfig cfg = smallConfig();
  cfg.teacher = "scripted";
  cfg.kickstart_coef = 0.5;
  cfg.kickstart_steps = 1000;
  const Ppo ppo(25, 5, cfg, 1);
  CHECK(ppo.kickstartCoef(0) == 0.5);
  CHECK(ppo.kickstartCoef(250) == Approx(0.375));
  CHECK(ppo.kickstartCoef(500) == Approx(0.25));
  CHECK(ppo.kickstartCoef(999) == Approx(0.0005));
  CHECK(ppo.kickstartCoef(1000) == 0);
  CHECK(ppo.kickstartCoef(5000) == 0);
  CHECK(Ppo(25, 5, smallConfig(), 1).kickstartCoef(0) == 0);  // no teacher: plain PPO
}

namespace {

// The scripted teacher's own surveys of the gridworld: `steps` steps it flies, labelled with its actions.
RolloutBuffer teacherSurveys(const Ppo& ppo, test::Gridworld& env, test::GridTeacher& teacher, int steps) {
  Collector col(21);
  col.restore(env);
  RolloutBuffer buf(steps, env.observationSize(), env.numActions());
  core::Rng rng(22);
  col.collect(env, ppo.model(), buf, ppo.config(), rng, &teacher, true);
  return buf;
}

// Cells of the gridworld where the greedy policy of `model` picks the teacher's move.
int cellsAgreeing(const ActorCritic<float>& model) {
  core::Rng rng(0);
  int agree = 0;
  for (int c = 0; c < test::Gridworld::kCells; ++c)
    if (test::Gridworld::visitable(c) &&
        model.act(test::Gridworld::observationOf(c), test::Gridworld::maskOf(c), rng, true).action ==
            test::Gridworld::shortestMove(c))
      ++agree;
  return agree;
}

constexpr int kVisitable = test::Gridworld::kCells - 4 - 1;  // the wall's 4 cells and the goal aside

}  // namespace

TEST_CASE("behaviour cloning lowers the cross-entropy to the teacher and reproduces its actions", "[rl]") {
  test::Gridworld env;
  test::GridTeacher teacher;
  rl::PpoConfig cfg = smallConfig();
  cfg.teacher = "scripted";
  cfg.bc_steps = 384;
  cfg.bc_epochs = 40;
  cfg.minibatch = 64;
  Ppo ppo(env.observationSize(), env.numActions(), cfg, 3);
  const RolloutBuffer demos = teacherSurveys(ppo, env, teacher, cfg.bc_steps);
  CHECK(teacher.calls == cfg.bc_steps);
  for (int i = 0; i < demos.size(); ++i) CHECK(demos.actions()[std::size_t(i)] == demos.teacherActions()[std::size_t(i)]);
  const int before = cellsAgreeing(ppo.model());
  const auto adam_steps = ppo.optimizer().state().step;
  const CloneStats st = ppo.clone(demos);
  INFO("cross-entropy " << st.first_cross_entropy << " -> " << st.cross_entropy << ", cells agreeing " << before
                        << " -> " << cellsAgreeing(ppo.model()));
  CHECK(st.epochs == 40);
  CHECK(st.minibatches == 40 * 6);
  CHECK(st.first_cross_entropy > 1.0);  // near uniform over 2-4 valid moves at the start
  CHECK(st.cross_entropy < 0.1);
  CHECK(st.agreement == 1.0);
  CHECK(cellsAgreeing(ppo.model()) == kVisitable);  // every cell, also those the surveys passed rarely
  CHECK(before < kVisitable);
  CHECK(ppo.optimizer().state().step == adam_steps);  // PPO's Adam starts fresh after cloning
}

TEST_CASE("the kickstarting term pulls a PPO update towards the teacher", "[rl]") {
  test::Gridworld env;
  test::GridTeacher teacher;
  rl::PpoConfig cfg = smallConfig();
  cfg.teacher = "scripted";
  cfg.kickstart_coef = 5;
  cfg.kickstart_steps = 1;
  Ppo plain(env.observationSize(), env.numActions(), cfg, 4), kicked(env.observationSize(), env.numActions(), cfg, 4);
  Collector col(9);
  col.restore(env);
  RolloutBuffer buf(cfg.buffer, env.observationSize(), env.numActions());
  core::Rng rng(10);
  col.collect(env, plain.model(), buf, cfg, rng, &teacher);
  int taught = 0;
  for (int i = 0; i < buf.size(); ++i) taught += buf.teacherActions()[std::size_t(i)] >= 0;
  CHECK(taught == buf.size());  // every state is labelled, the model's own actions are taken
  const auto crossEntropy = [&buf, &cfg](Ppo& p) {
    std::vector<int> all(std::size_t(buf.size()));
    std::iota(all.begin(), all.end(), 0);
    return cloneLoss(p.model(), gatherMinibatch<float>(buf, all), cfg, false).cross_entropy;
  };
  const double start = crossEntropy(plain);
  // A few updates on the same rollout: Adam's first steps are about lr per parameter whatever the term.
  UpdateStats p, k;
  for (int i = 0; i < 5; ++i) {
    p = plain.update(buf, i, 1e-3, 0.0);
    k = kicked.update(buf, i, 1e-3, 5.0);
  }
  CHECK(p.kickstart_coef == 0);
  CHECK(k.kickstart_coef == 5);
  CHECK(k.kickstart_loss > 0);
  CHECK(crossEntropy(kicked) < crossEntropy(plain) - 0.1);
  CHECK(crossEntropy(kicked) < start - 0.1);
}
