#pragma once
// The teacher a PPO run learns from first (rl/trainer.hpp: behaviour cloning, then kickstarting):
// the rule policy ppo.teacher names, one per env of the training mix, the one of the env playing the
// current episode acting. The rule is the very policy `shm_cosim --policy NAME` flies
// (makeRulePolicy), reading its env's state, so the teacher's action in a state is the rule's.

#include "experiment/env_factory.hpp"
#include "rl/policy.hpp"

#include <memory>
#include <string>
#include <vector>

namespace shm::experiment {

class MixTeacher final : public rl::Policy {
public:
  /// The rule `name` over every member of `mix` (which must outlive it). Throws core::Error("config",
  /// "ppo.teacher = ...") naming the allowed rules for any other name.
  MixTeacher(const std::string& name, const MixBundle& mix);

  /// The current member's rule's action.
  int act(const rl::Observation& obs, const rl::ActionMask& mask, core::Rng& rng) override;

private:
  const rl::EnvMix& mix_;
  std::vector<std::unique_ptr<rl::Policy>> rules_;  ///< one per member, in member order
};

/// Throws MixTeacher's core::Error when `name` is neither empty nor a rule policy's name.
void checkTeacher(const std::string& name);

}  // namespace shm::experiment
