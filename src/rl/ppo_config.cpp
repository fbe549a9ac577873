#include "rl/ppo_config.hpp"

#include "core/checker.hpp"

namespace shm::rl {

void validate(const PpoConfig& ppo, const std::string& origin) {
  PpoConfig copy = ppo;  // the rules take the reader's out-parameters; checking changes nothing
  const core::Checker checker("ppo", origin);
  visitFields(checker, copy);
}

}  // namespace shm::rl
