#pragma once
// The PPO objective on one minibatch, with its gradient written by hand (SB3 semantics):
//   L = -mean(min(A r, A clip(r, 1-eps, 1+eps)))  +  ent_coef * (-mean H)  +  vf_coef * mean((R - V')^2)
//       + ks_coef * mean(-log pi(a_T|s))
// where r = exp(log pi(a|s) - log pi_old(a|s)), A the minibatch-normalised advantages, H the masked
// policy entropy, and V' = V_old + clip(V - V_old, -value_clip, value_clip) when value_clip > 0, else V.
// The last term is kickstarting's (Schmitt et al. 2018, Sec. 3): the cross-entropy from the teacher's
// distribution to the student's, which for a rule that picks one action a_T is -log pi(a_T|s); samples
// without a teacher action add nothing. Behaviour cloning (cloneLoss) is that cross-entropy alone with
// the value regression on the teacher's returns, so PPO starts with a critic that knows the teacher.
// Templated on the scalar so the finite-difference test runs the very same code in double.

#include "rl/ppo_config.hpp"
#include "rl/actor_critic.hpp"
#include "rl/buffer.hpp"

#include <optional>
#include <vector>

namespace shm::rl {

/// One minibatch of rollout data: one column / entry per sample.
template <class T>
struct Minibatch {
  nn::Mat<T> obs;
  MaskMatrix masks;
  std::vector<int> actions;
  std::vector<int> teacher_actions;  ///< -1 where no teacher acted
  nn::Vec<T> old_log_probs, old_values, advantages, returns;
};

/// The loss, its parts and the diagnostics SB3 logs, averaged over the minibatch.
struct LossParts {
  double total = 0;
  double policy = 0;         ///< clipped surrogate loss
  double value = 0;          ///< value loss (before vf_coef)
  double entropy = 0;        ///< entropy loss = -mean entropy (before ent_coef)
  double approx_kl = 0;      ///< mean((r - 1) - log r), the estimator SB3 and CleanRL use
  double clip_fraction = 0;  ///< share of samples with |r - 1| > clip
  double kickstart = 0;      ///< mean -log pi(a_T|s) over the samples with a teacher action (before ks_coef)
};

/// Advantage statistics of a minibatch computed elsewhere (over every rank's minibatch in data-parallel
/// training): mean and unbiased standard deviation.
struct AdvantageStats {
  double mean = 0, sd = 0;
};

/// Copies the samples `idx` of a finished buffer into a minibatch of scalar T.
template <class T>
Minibatch<T> gatherMinibatch(const RolloutBuffer& buf, const std::vector<int>& idx);

/// Evaluates the PPO loss of `mb` under `ac`. With `gradients` it also runs the backward passes and
/// adds dL/dparams to both networks' gradients (the caller zeroes them first). Advantages are
/// normalised by `adv_stats` when given, else by the minibatch's own when it has more than one sample.
/// `kickstart_coef` weighs the teacher cross-entropy (0: plain PPO).
template <class T>
LossParts ppoLoss(ActorCritic<T>& ac, const Minibatch<T>& mb, const PpoConfig& cfg, bool gradients,
                  const std::optional<AdvantageStats>& adv_stats = std::nullopt, double kickstart_coef = 0.0);

/// What one behaviour-cloning minibatch did.
struct CloneParts {
  double total = 0;
  double cross_entropy = 0;  ///< mean -log pi(a_T|s) over the samples with a teacher action
  double value = 0;          ///< mean (R - V)^2 (before vf_coef)
  double agreement = 0;      ///< share of those samples whose most likely action is a_T
};

/// Behaviour cloning on `mb`: cross_entropy + value_coef * value, averaged over the samples that
/// carry a teacher action (core::Error("rl") when none does); with `gradients` the backward passes
/// add dL/dparams as ppoLoss does.
template <class T>
CloneParts cloneLoss(ActorCritic<T>& ac, const Minibatch<T>& mb, const PpoConfig& cfg, bool gradients);

}  // namespace shm::rl
