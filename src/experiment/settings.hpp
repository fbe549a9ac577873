#pragma once
// Every setting of a run: config's sections and the PPO learner's, which rl owns (rl/ppo_config.hpp)
// and config reads from the same file's `ppo` section. Settings load here, so every tool reading a
// file with a `ppo` section accepts it and checks it once, where it is loaded.

#include "config/settings.hpp"
#include "rl/ppo_config.hpp"

#include <string>
#include <vector>

namespace shm::experiment {

struct Settings : config::Settings {
  rl::PpoConfig ppo;  ///< the learner's settings (Table II), checked by rl's rules at load
};

/// config::loadSettings with the `ppo` section read by rl's rules; errors as config's.
Settings loadSettings(const std::string& path, const std::vector<config::Override>& overrides = {});

/// config::parseSettings likewise (tests, inline configs); `origin` names the text in messages.
Settings parseSettings(const std::string& yaml, const std::string& origin = "<inline>",
                       const std::vector<config::Override>& overrides = {});

}  // namespace shm::experiment
