#include <catch2/catch.hpp>

#include "core/error.hpp"
#include "gridworld.hpp"
#include "rl/evaluate.hpp"

using namespace shm;
using namespace shm::rl;

namespace {
// Never ends: evaluation must refuse to loop forever.
struct Endless final : Env {
  Observation reset(std::uint64_t) override { return Observation::Zero(1); }
  StepResult step(int) override { return {Observation::Zero(1), 0.0, false, false, {}}; }
  ActionMask actionMask() const override { return {true}; }
  int observationSize() const override { return 1; }
  int numActions() const override { return 1; }
};
}  // namespace

TEST_CASE("evaluation runs whole episodes, reproducibly per seed", "[rl]") {
  test::Gridworld env;
  RandomPolicy p;
  const EvalResult a = runEpisodes(env, p, 6, 42), b = runEpisodes(env, p, 6, 42);
  REQUIRE(a.episodes.size() == 6);
  double sum = 0;
  for (std::size_t i = 0; i < 6; ++i) {
    CHECK(a.episodes[i].reward == b.episodes[i].reward);
    CHECK(a.episodes[i].length <= test::Gridworld::kLimit);
    CHECK(a.episodes[i].info.at("steps") == a.episodes[i].length);
    sum += a.episodes[i].reward;
  }
  CHECK(a.mean_reward == Approx(sum / 6));
  Endless e;
  CHECK_THROWS_WITH(runEpisodes(e, p, 1, 1, 500), Catch::Contains("did not end within 500 steps"));
}
