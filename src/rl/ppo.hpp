#pragma once
// The PPO update (Schulman et al. 2017, with Stable-Baselines3's choices): given a finished rollout
// buffer, `epochs` passes over it in shuffled minibatches; per minibatch the loss of ppo_loss.hpp, its
// gradient, an optional gradient hook (the place for a data-parallel all-reduce of the flat gradient,
// as in OpenAI baselines' MpiAdam / DD-PPO), global grad-norm clipping and one Adam step. Optional
// target-KL early stop ends the update when approx KL exceeds 1.5 x target_kl (SB3's rule). The class
// holds no I/O and no clock: everything it does follows from its inputs and seeds. In data-parallel
// training (setCollective with more than one rank) the advantage statistics of each minibatch and the
// approx KL that decides the early stop are taken over every rank's minibatch, so all ranks normalise
// alike and stop at the same minibatch.

#include "rl/ppo_config.hpp"
#include "nn/adam.hpp"
#include "rl/actor_critic.hpp"
#include "rl/buffer.hpp"
#include "rl/collective.hpp"

#include <cstdint>
#include <functional>

namespace shm::rl {

/// Called with the flat gradient (actor then critic) before clipping; may change it in place.
using GradientHook = std::function<void(Eigen::VectorXf&)>;

/// What one update did, averaged over its minibatches (SB3's train/ logs).
struct UpdateStats {
  double policy_loss = 0, value_loss = 0, entropy_loss = 0;
  double approx_kl = 0, clip_fraction = 0;
  double explained_variance = 0;  ///< of the rollout's values against its returns
  double learning_rate = 0;       ///< the rate this update used
  double grad_norm = 0;           ///< mean global gradient norm before clipping
  double kickstart_coef = 0;      ///< the teacher cross-entropy's weight this update used
  double kickstart_loss = 0;      ///< mean teacher cross-entropy -log pi(a_T|s) (0 with no teacher)
  int epochs = 0;                 ///< epochs run (fewer than configured after a KL early stop)
  int minibatches = 0;            ///< Adam steps taken
  bool early_stopped = false;
};

/// What behaviour cloning did: the figures of its first and last epoch, over all ranks.
struct CloneStats {
  int samples = 0;                ///< teacher steps cloned on this rank
  int epochs = 0, minibatches = 0;
  double first_cross_entropy = 0;  ///< mean -log pi(a_T|s) in the first epoch
  double cross_entropy = 0;        ///< ... in the last epoch
  double agreement = 0;            ///< share of the last epoch's samples whose likeliest action is a_T
  double value_loss = 0;           ///< mean (R - V)^2 in the last epoch
};

class Ppo {
public:
  /// Networks for `obs_size` observations and `num_actions` actions, initialised from `seed`.
  /// Throws core::Error("config") for a setting out of its range (rl::validate, as at load).
  Ppo(int obs_size, int num_actions, const PpoConfig& cfg, std::uint64_t seed);

  /// The learning rate of update `index` (0-based) out of `total` updates: constant, or with
  /// anneal_lr decayed linearly from learning_rate to learning_rate / total (CleanRL's schedule).
  double learningRate(std::int64_t index, std::int64_t total) const;

  /// The teacher cross-entropy's weight for an update whose rollout starts after `steps` PPO steps
  /// (all ranks): kickstart_coef falling linearly to 0 at kickstart_steps, 0 from there on.
  double kickstartCoef(std::int64_t steps) const;

  /// Runs one update on a finished buffer at learning rate `lr`, with the teacher cross-entropy
  /// weighed by `kickstart_coef` on the samples that carry a teacher action; `index` seeds its
  /// minibatch shuffles.
  UpdateStats update(const RolloutBuffer& buf, std::int64_t index, double lr, double kickstart_coef = 0.0);

  /// Behaviour cloning: bc_epochs passes over `buf` (the teacher's own surveys, a teacher action on
  /// every sample, returns by finish()) in shuffled minibatches of `minibatch`, each one step of an
  /// Adam of its own at learning_rate on cloneLoss, through the gradient hook and the grad-norm clip
  /// as PPO's steps. The networks change; PPO's Adam state does not.
  CloneStats clone(const RolloutBuffer& buf);

  /// Installs (or with an empty function removes) the gradient hook.
  void setGradientHook(GradientHook hook) { hook_ = std::move(hook); }
  /// Shares minibatch statistics with the other ranks of `group` (null or one rank: none shared).
  void setCollective(const Collective* group) { group_ = group; }

  ActorCritic<float>& model() { return model_; }
  const ActorCritic<float>& model() const { return model_; }
  nn::Adam<float>& optimizer() { return adam_; }
  const nn::Adam<float>& optimizer() const { return adam_; }
  const PpoConfig& config() const { return cfg_; }

private:
  PpoConfig cfg_;
  std::uint64_t seed_;
  ActorCritic<float> model_;
  nn::Adam<float> adam_;
  GradientHook hook_;
  const Collective* group_ = nullptr;
};

}  // namespace shm::rl
