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

TEST_CASE("the teacher settings are checked: cloning or kickstarting needs a teacher, a decay needs its steps", "[rl]") {
  rl::PpoConfig cfg;
  cfg.bc_steps = 1000;
  CHECK_THROWS_WITH(rl::validate(cfg), Contains("ppo.teacher is empty, but ppo.bc_steps or ppo.kickstart_coef asks for one"));
  cfg.teacher = "queue-aware";
  CHECK_NOTHROW(rl::validate(cfg));
  cfg.kickstart_coef = 0.5;
  CHECK_THROWS_WITH(rl::validate(cfg), Contains("ppo.kickstart_steps = 0 with ppo.kickstart_coef > 0"));
  cfg.kickstart_steps = 100000;
  CHECK_NOTHROW(rl::validate(cfg));
  cfg.kickstart_coef = -1;
  CHECK_THROWS_WITH(rl::validate(cfg), Contains("ppo.kickstart_coef = -1 is out of range [0, 100]"));
  cfg = {};
  cfg.bc_epochs = 0;
  CHECK_THROWS_WITH(rl::validate(cfg), Contains("ppo.bc_epochs = 0 is out of range [1, 10000]"));
}
