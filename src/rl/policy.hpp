#pragma once
// Policies: anything that picks a valid action for an observation. The random policy is the paper's
// baseline; PpoPolicy runs a trained actor-critic, greedy (the default for evaluation and shm_cosim)
// or sampled.

#include "core/rng.hpp"
#include "rl/actor_critic.hpp"
#include "rl/env.hpp"

namespace shm::rl {

class Policy {
public:
  virtual ~Policy() = default;
  /// A valid action under `mask` for `obs`; randomness only from `rng`.
  virtual int act(const Observation& obs, const ActionMask& mask, core::Rng& rng) = 0;
};

/// Uniform over the valid actions.
class RandomPolicy final : public Policy {
public:
  /// One uniform draw among the true flags of `mask`; core::Error("rl") if there are none.
  int act(const Observation& obs, const ActionMask& mask, core::Rng& rng) override;
};

/// A trained actor-critic as a policy (it keeps its own copy of the networks).
class PpoPolicy final : public Policy {
public:
  /// Wraps a copy of `model`; greedy picks the most likely valid action, else one is sampled.
  PpoPolicy(const ActorCritic<float>& model, bool greedy = true) : model_(model), greedy_(greedy) {}
  /// The chosen action (see ActorCritic::act).
  int act(const Observation& obs, const ActionMask& mask, core::Rng& rng) override {
    return model_.act(obs, mask, rng, greedy_).action;
  }
  const ActorCritic<float>& model() const { return model_; }

private:
  ActorCritic<float> model_;
  bool greedy_;
};

}  // namespace shm::rl
