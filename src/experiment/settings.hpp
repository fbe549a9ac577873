#pragma once
// Every setting of a run: config's sections, the PPO learner's, which rl owns (rl/ppo_config.hpp)
// and config reads from the same file's `ppo` section, and the twin's (`twin`: twin/growth.hpp,
// twin/tracking.hpp). Settings load here, so every tool reading a file with these sections accepts
// them and checks them once, where it is loaded.

#include "config/settings.hpp"
#include "config/section.hpp"
#include "rl/ppo_config.hpp"
#include "twin/growth.hpp"
#include "twin/tracking.hpp"

#include <string>
#include <vector>

namespace shm::experiment {

struct Settings : config::Settings {
  rl::PpoConfig ppo;  ///< the learner's settings (Table II), checked by rl's rules at load
  twin::GrowthLaw twin_growth;      ///< section `twin`: crack growth between surveys (twin/growth.hpp)
  twin::TrackerConfig twin_tracker; ///< section `twin`: tracking across surveys (twin/tracking.hpp)
};

/// The sections other modules own (ppo, twin), read into `s` as config reads its own.
std::vector<config::Section> ownedSections(Settings& s);

/// config::loadSettings with the `ppo` section read by rl's rules; errors as config's.
Settings loadSettings(const std::string& path, const std::vector<config::Override>& overrides = {});

/// config::parseSettings likewise (tests, inline configs); `origin` names the text in messages.
Settings parseSettings(const std::string& yaml, const std::string& origin = "<inline>",
                       const std::vector<config::Override>& overrides = {});

}  // namespace shm::experiment
