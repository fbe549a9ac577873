#include <catch2/catch.hpp>

#include "core/error.hpp"
#include "rl/ppo.hpp"
#include "rl/ppo_config.hpp"

using namespace shm;
using Catch::Matchers::Contains;

TEST_CASE("validate passes the defaults and names the first setting out of its range", "[rl]") {
  rl::PpoConfig cfg;
  CHECK_NOTHROW(rl::validate(cfg));
  cfg.gamma = 1.5;
  CHECK_THROWS_WITH(rl::validate(cfg, "code"), Contains("code: ppo.gamma = 1.5 is out of range [0, 1]"));
  cfg = {};
  cfg.minibatch = cfg.buffer + 1;
  CHECK_THROWS_WITH(rl::validate(cfg), Contains("ppo.minibatch = 3073 must not exceed ppo.buffer"));
  cfg = {};
  cfg.hidden.clear();
  CHECK_THROWS_WITH(rl::validate(cfg), Contains("ppo.hidden must not be empty"));
}

TEST_CASE("a PPO learner is not built from settings out of range", "[rl]") {
  rl::PpoConfig cfg;
  cfg.hidden = {8};
  cfg.buffer = 16;
  cfg.minibatch = 0;
  CHECK_THROWS_WITH(rl::Ppo(4, 3, cfg, 1), Contains("ppo.minibatch = 0 is out of range"));
}
