#include <catch2/catch.hpp>

#include "core/error.hpp"
#include "nn/dense.hpp"
#include "rl/actor_critic.hpp"

#include <cmath>

using namespace shm;
using namespace shm::rl;

namespace {
nn::Dense<float>& lastDense(nn::Sequential<float>& net) {
  return dynamic_cast<nn::Dense<float>&>(net.layer(net.size() - 1));
}
}  // namespace

TEST_CASE("actor-critic networks have Table II's shape and the PPO head gains", "[rl]") {
  core::Rng rng(3);
  ActorCritic<float> ac(100, 5, {256, 256}, rng);
  CHECK(ac.actor().size() == 5);  // dense relu dense relu dense
  CHECK(ac.actor().outputShape().size() == 5);
  CHECK(ac.critic().outputShape().size() == 1);
  CHECK(ac.numParams() == (100 * 256 + 256 + 256 * 256 + 256 + 256 * 5 + 5) + (100 * 256 + 256 + 256 * 256 + 256 + 257));
  // Orthogonal rows times the gain: the policy head's rows have norm 0.01, the value head's norm 1.
  CHECK(lastDense(ac.actor()).weight().value.row(2).norm() == Approx(0.01).epsilon(1e-3));
  CHECK(lastDense(ac.critic()).weight().value.row(0).norm() == Approx(1.0).epsilon(1e-3));
  auto& h = dynamic_cast<nn::Dense<float>&>(ac.actor().layer(2));
  CHECK(h.weight().value.row(7).norm() == Approx(std::sqrt(2.0)).epsilon(1e-3));
  const nn::Vec<float> flat = ac.flatParams();
  ActorCritic<float> other(100, 5, {256, 256}, rng);
  other.setFlatParams(flat);
  CHECK(other.flatParams() == flat);
  CHECK_THROWS_AS(other.setFlatParams(flat.head(10)), core::Error);
}

TEST_CASE("act samples the masked categorical, greedy takes the best valid action", "[rl]") {
  core::Rng rng(4);
  ActorCritic<float> ac(3, 4, {8}, rng);
  // Zero policy weights and chosen biases make the logits, hence the probabilities, known exactly.
  lastDense(ac.actor()).weight().value.setZero();
  lastDense(ac.actor()).bias().value << 0.0f, std::log(2.0f), std::log(3.0f), 5.0f;
  const Observation obs = Observation::Ones(3);
  const ActionMask mask{true, true, true, false};  // the 5.0 logit is masked out
  CHECK(ac.act(obs, mask, rng, true).action == 2);
  int counts[4] = {0, 0, 0, 0};
  const int n = 30000;
  for (int i = 0; i < n; ++i) {
    const ActStep s = ac.act(obs, mask, rng, false);
    ++counts[s.action];
    if (i == 0) CHECK(s.log_prob == Approx(std::log((s.action + 1) / 6.0)).epsilon(1e-5));
  }
  CHECK(counts[3] == 0);
  CHECK(counts[0] / double(n) == Approx(1 / 6.0).margin(0.01));
  CHECK(counts[1] / double(n) == Approx(2 / 6.0).margin(0.01));
  CHECK(counts[2] / double(n) == Approx(3 / 6.0).margin(0.01));
  CHECK(ac.act(obs, mask, rng, false).value == ac.value(obs));
  CHECK_THROWS_AS(ac.act(Observation::Ones(4), mask, rng, true), core::Error);
  CHECK_THROWS_AS(ac.act(obs, {true, true}, rng, true), core::Error);
}
