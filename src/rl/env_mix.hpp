#pragma once
// Several environments behind one rl::Env, for training one policy over settings that cannot share
// an env (another bridge, another detector): each reset(seed) picks one member from the seed alone,
// so an episode seed still names one episode and the trainer's replay and evaluation stay exact.
// A member's weight is its share of the episodes (all 1: each member equally often). The members
// must agree on observationSize() and numActions(); the constructor checks it once.

#include "rl/env.hpp"

#include <cstdint>
#include <memory>
#include <vector>

namespace shm::rl {

class EnvMix final : public Env {
public:
  /// Throws core::Error("env mix", ...) for no member, a null one, one whose observation or
  /// action set differs from member 0's (naming the member and both sizes), or weights that are
  /// not one positive integer per member. No weights: every member weighs 1.
  explicit EnvMix(std::vector<Env*> members, std::vector<std::uint64_t> weights = {});

  /// The member reset(seed) plays: a pure function of the seed.
  std::size_t memberOf(std::uint64_t seed) const;
  /// Member m's share of the episodes, 0-1.
  double share(std::size_t m) const { return double(weights_.at(m)) / double(total_weight_); }
  /// The member of the current episode (0 before the first reset).
  std::size_t current() const { return current_; }

  Observation reset(std::uint64_t seed) override;
  StepResult step(int action) override;
  ActionMask actionMask() const override;
  int observationSize() const override;
  int numActions() const override;

private:
  std::vector<Env*> members_;
  std::vector<std::uint64_t> weights_;  ///< episodes of each member per sum of weights
  std::uint64_t total_weight_ = 0;
  std::size_t current_ = 0;
};

}  // namespace shm::rl
