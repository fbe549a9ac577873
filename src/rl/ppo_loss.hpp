#pragma once
// The PPO objective on one minibatch, with its gradient written by hand (SB3 semantics):
//   L = -mean(min(A r, A clip(r, 1-eps, 1+eps)))  +  ent_coef * (-mean H)  +  vf_coef * mean((R - V')^2)
// where r = exp(log pi(a|s) - log pi_old(a|s)), A the minibatch-normalised advantages, H the masked
// policy entropy, and V' = V_old + clip(V - V_old, -value_clip, value_clip) when value_clip > 0, else V.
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
template <class T>
LossParts ppoLoss(ActorCritic<T>& ac, const Minibatch<T>& mb, const PpoConfig& cfg, bool gradients,
                  const std::optional<AdvantageStats>& adv_stats = std::nullopt);

}  // namespace shm::rl
