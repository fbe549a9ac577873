#include <catch2/catch.hpp>

#include "gridworld.hpp"
#include "rl/conformance.hpp"

#include <limits>

using namespace shm::rl;

namespace {

// A configurable misbehaving environment: each flag breaks one promise of the interface.
struct Faulty final : Env {
  bool nan_obs = false, wrong_size = false, never_ends = false, no_valid = false, drifts = false, throws = false;
  int t = 0;
  long resets = 0;
  Observation reset(std::uint64_t seed) override {
    t = 0;
    ++resets;
    return obs(double(seed % 7));
  }
  StepResult step(int action) override {
    if (throws) throw std::runtime_error("boom");
    ++t;
    StepResult r;
    r.observation = obs(action);
    r.reward = drifts ? double(resets) : -1.0;  // state leaking across episodes breaks determinism
    r.terminated = !never_ends && t >= 5;
    return r;
  }
  ActionMask actionMask() const override { return no_valid ? ActionMask(2, false) : ActionMask{true, true}; }
  int observationSize() const override { return 3; }
  int numActions() const override { return 2; }
  Observation obs(double v) const {
    Observation o = Observation::Constant(wrong_size && t > 2 ? 4 : 3, float(v));
    if (nan_obs && t == 3) o[1] = std::numeric_limits<float>::quiet_NaN();
    return o;
  }
};

bool mentions(const ConformanceResult& r, const std::string& what) {
  return r.report().find(what) != std::string::npos;
}

}  // namespace

TEST_CASE("the test gridworld conforms to the Env interface", "[rl]") {
  test::Gridworld g;
  const ConformanceResult r = checkConformance(g, {8, 200, 7});
  INFO(r.report());
  CHECK(r.ok());
  CHECK(r.episodes == 8);
  CHECK(r.steps > 8);
}

TEST_CASE("a well-behaved faulty env passes, and each broken promise is named", "[rl]") {
  Faulty ok;
  CHECK(checkConformance(ok).ok());
  ConformanceOptions opts{2, 50, 1};
  Faulty a;
  a.nan_obs = true;
  CHECK(mentions(checkConformance(a, opts), "non-finite"));
  Faulty b;
  b.wrong_size = true;
  CHECK(mentions(checkConformance(b, opts), "observation has 4 values"));
  Faulty c;
  c.never_ends = true;
  CHECK(mentions(checkConformance(c, opts), "no end within 50 steps"));
  Faulty d;
  d.no_valid = true;
  CHECK(mentions(checkConformance(d, opts), "no valid action"));
  Faulty e;
  e.drifts = true;
  CHECK(mentions(checkConformance(e, opts), "replay differs in rewards"));
  Faulty f;
  f.throws = true;
  CHECK(mentions(checkConformance(f, opts), "threw: boom"));
}
