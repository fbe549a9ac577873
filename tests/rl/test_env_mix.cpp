#include <catch2/catch.hpp>

#include "core/error.hpp"
#include "gridworld.hpp"
#include "rl/conformance.hpp"
#include "rl/env_mix.hpp"

using namespace shm::rl;

namespace {

// Ends after `length` steps; every observation holds its tag, so a test sees which member played.
struct Tagged final : Env {
  float tag = 0;
  int length = 3, size = 2, actions = 2, t = 0;
  long resets = 0;
  Observation reset(std::uint64_t) override {
    t = 0;
    ++resets;
    return Observation::Constant(size, tag);
  }
  StepResult step(int) override {
    StepResult r;
    r.observation = Observation::Constant(size, tag);
    r.reward = tag;
    r.terminated = ++t >= length;
    return r;
  }
  ActionMask actionMask() const override { return ActionMask(std::size_t(actions), true); }
  int observationSize() const override { return size; }
  int numActions() const override { return actions; }
};

}  // namespace

TEST_CASE("an env mix plays the member its seed picks, whole episodes at a time", "[rl]") {
  Tagged a, b;
  a.tag = 1, b.tag = 2, b.length = 5;
  EnvMix mix({&a, &b});
  int played[2] = {0, 0};
  for (std::uint64_t seed = 0; seed < 400; ++seed) {
    const std::size_t m = mix.memberOf(seed);
    REQUIRE(m < 2);
    CHECK(mix.memberOf(seed) == m);  // a pure function of the seed
    const Observation o = mix.reset(seed);
    CHECK(mix.current() == m);
    CHECK(o[0] == float(m + 1));
    int steps = 0;
    for (StepResult r; !r.terminated; ++steps) {
      r = mix.step(0);
      CHECK(r.reward == double(m + 1));
    }
    CHECK(steps == (m == 0 ? 3 : 5));
    ++played[m];
  }
  CHECK(played[0] > 150);
  CHECK(played[1] > 150);
  CHECK(a.resets == played[0]);
  CHECK(b.resets == played[1]);
}

TEST_CASE("an env mix plays each member in proportion to its weight", "[rl]") {
  Tagged a, b, c;
  EnvMix mix({&a, &b, &c}, {1, 3, 6});
  int played[3] = {0, 0, 0};
  for (std::uint64_t seed = 0; seed < 5000; ++seed) ++played[mix.memberOf(seed)];
  CHECK(played[0] == Approx(500).margin(100));
  CHECK(played[1] == Approx(1500).margin(150));
  CHECK(played[2] == Approx(3000).margin(200));
  EnvMix even({&a, &b, &c}, {1, 1, 1}), plain({&a, &b, &c});
  for (std::uint64_t seed = 0; seed < 100; ++seed) CHECK(even.memberOf(seed) == plain.memberOf(seed));
  CHECK(mix.share(2) == Approx(0.6));
  CHECK_THROWS_WITH(EnvMix({&a, &b}, {1}), Catch::Contains("1 weights for 2 members"));
  CHECK_THROWS_WITH(EnvMix({&a, &b}, {1, 0}), Catch::Contains("member 1 has weight 0"));
}

TEST_CASE("an env mix of gridworlds conforms to the Env interface", "[rl]") {
  test::Gridworld g1, g2;
  EnvMix mix({&g1, &g2});
  const ConformanceResult r = checkConformance(mix, {8, 200, 3});
  INFO(r.report());
  CHECK(r.ok());
}

TEST_CASE("an env mix rejects members that disagree on the observation or the actions", "[rl]") {
  Tagged a, wide, more;
  wide.size = 3;
  more.actions = 4;
  CHECK_THROWS_WITH(EnvMix({&a, &wide}), Catch::Contains("member 1 has observations of 3 values, member 0 of 2"));
  CHECK_THROWS_WITH(EnvMix({&a, &a, &more}), Catch::Contains("member 2 has 4 actions, member 0 2"));
  CHECK_THROWS_WITH(EnvMix({}), Catch::Contains("at least one member"));
  CHECK_THROWS_WITH(EnvMix({&a, nullptr}), Catch::Contains("member 1 is null"));
}
