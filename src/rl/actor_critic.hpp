#pragma once
// PPO's actor-critic: separate actor (logits) and critic (value) MLPs as in SB3's MlpPolicy with
// separate networks, hidden widths from PpoConfig.hidden (Table II: 2 x 256, ReLU), orthogonal init with
// gain sqrt 2 on hidden layers, 0.01 on the policy head and 1 on the value head. The two networks are
// trained by one Adam over their concatenated parameters (actor first), which is also the order of the
// flat parameter and gradient vectors handed to a data-parallel all-reduce.

#include "core/rng.hpp"
#include "nn/sequential.hpp"
#include "rl/env.hpp"

#include <vector>

namespace shm::rl {

/// One decision: the action, its log-probability under the policy and the critic's V(s).
struct ActStep {
  int action = 0;
  float log_prob = 0;
  float value = 0;
};

template <class T>
class ActorCritic {
public:
  /// Builds and initialises both networks from `rng` (actor first, then critic).
  ActorCritic(int obs_size, int num_actions, const std::vector<int>& hidden, core::Rng& rng);

  int observationSize() const { return actor_.inputShape().size(); }
  int numActions() const { return actor_.outputShape().size(); }
  nn::Sequential<T>& actor() { return actor_; }
  nn::Sequential<T>& critic() { return critic_; }
  const nn::Sequential<T>& actor() const { return actor_; }
  const nn::Sequential<T>& critic() const { return critic_; }

  /// Actor's then critic's trainable tensors, the order the optimiser sees.
  std::vector<nn::ParamRef<T>> params();
  /// Total parameter count of both networks.
  Eigen::Index numParams() const { return actor_.numParams() + critic_.numParams(); }
  /// Actor's then critic's parameters as one vector.
  nn::Vec<T> flatParams() const;
  /// Inverse of flatParams(); core::Error("nn") on a size mismatch.
  void setFlatParams(const nn::Vec<T>& flat);
  /// Gradients in flatParams() order.
  nn::Vec<T> flatGrads() const;
  /// Inverse of flatGrads() (after an all-reduce).
  void setFlatGrads(const nn::Vec<T>& flat);
  /// Zeroes both networks' gradients.
  void zeroGrads();

  /// Picks an action for one observation: sampled from the masked categorical with `rng`, or the
  /// most likely valid action when `greedy` (lowest index on ties; rng untouched).
  ActStep act(const Observation& obs, const ActionMask& mask, core::Rng& rng, bool greedy) const;
  /// The critic's V(s) for one observation.
  float value(const Observation& obs) const;

private:
  nn::Sequential<T> actor_, critic_;
};

}  // namespace shm::rl
