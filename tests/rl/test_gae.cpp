#include <catch2/catch.hpp>

#include "core/error.hpp"
#include "rl/gae.hpp"

#include <cmath>

using namespace shm::rl;

namespace {
Eigen::VectorXf vec(std::initializer_list<float> v) {
  Eigen::VectorXf r(Eigen::Index(v.size()));
  Eigen::Index i = 0;
  for (float x : v) r[i++] = x;
  return r;
}
}  // namespace

TEST_CASE("gae matches a hand computation inside one episode", "[rl]") {
  // gamma 0.5, lambda 0.5: delta_t = r_t + 0.5 V_{t+1} - V_t, A_t = delta_t + 0.25 A_{t+1}.
  const GaeResult g = computeGae(vec({1, 2, 3}), vec({0.5f, 1, 2}), {false, false, false}, vec({0, 0, 0}), 4.0f, 0.5, 0.5);
  // delta = (1 + 0.5 - 0.5, 2 + 1 - 1, 3 + 2 - 2) = (1, 2, 3); A2 = 3, A1 = 2 + 0.75, A0 = 1 + 0.6875.
  CHECK(g.advantages[2] == Approx(3.0));
  CHECK(g.advantages[1] == Approx(2.75));
  CHECK(g.advantages[0] == Approx(1.6875));
  CHECK(g.returns[0] == Approx(1.6875 + 0.5));
  CHECK(g.returns[2] == Approx(5.0));
}

TEST_CASE("gae stops at a terminal step and bootstraps a truncated one from its end value", "[rl]") {
  const Eigen::VectorXf r = vec({1, 1, 1, 1}), v = vec({2, 2, 2, 2});
  // Step 1 terminates (end value ignored -> 0 is what the buffer stores), step 3 is truncated with V(s_final) = 10.
  const GaeResult g = computeGae(r, v, {false, true, false, true}, vec({0, 0, 0, 10}), 99.0f, 0.9, 1.0);
  CHECK(g.advantages[3] == Approx(1 + 0.9 * 10 - 2));  // the 99 after the rollout is not used
  CHECK(g.advantages[2] == Approx((1 + 0.9 * 2 - 2) + 0.9 * g.advantages[3]));
  CHECK(g.advantages[1] == Approx(1 - 2.0));           // terminal: no bootstrap, no carry
  CHECK(g.advantages[0] == Approx((1 + 0.9 * 2 - 2) + 0.9 * g.advantages[1]));
}

TEST_CASE("gae with lambda 1 and no value gives discounted returns; lambda 0 gives one-step TD", "[rl]") {
  const Eigen::VectorXf r = vec({1, 2, 3}), zero = vec({0, 0, 0});
  const GaeResult mc = computeGae(r, zero, {false, false, true}, zero, 0.0f, 0.9, 1.0);
  CHECK(mc.returns[0] == Approx(1 + 0.9 * 2 + 0.81 * 3));
  const Eigen::VectorXf v = vec({1, 1, 1});
  const GaeResult td = computeGae(r, v, {false, false, false}, zero, 5.0f, 0.9, 0.0);
  CHECK(td.advantages[2] == Approx(3 + 0.9 * 5 - 1));
  CHECK(td.advantages[0] == Approx(1 + 0.9 * 1 - 1));
}

TEST_CASE("gae rejects inputs of different lengths", "[rl]") {
  CHECK_THROWS_AS(computeGae(vec({1, 2}), vec({1}), {false, false}, vec({0, 0}), 0.0f, 0.9, 0.9), shm::core::Error);
}

TEST_CASE("explained variance is 1 for a perfect critic, 0 for the mean, NaN for constant returns", "[rl]") {
  const Eigen::VectorXf ret = vec({1, 2, 3, 4});
  CHECK(explainedVariance(ret, ret) == Approx(1.0));
  CHECK(explainedVariance(vec({2.5f, 2.5f, 2.5f, 2.5f}), ret) == Approx(0.0).margin(1e-12));
  CHECK(explainedVariance(vec({4, 3, 2, 1}), ret) < 0);
  CHECK(std::isnan(explainedVariance(ret, vec({1, 1, 1, 1}))));
}
