#pragma once
// Generalised advantage estimation (Schulman et al. 2016) over one rollout that may span several
// episodes. An episode boundary stops the recursion; what the boundary step bootstraps from is the
// caller's choice per step (`end_values`): 0 after a terminal state, V(s_final) after a time-limit
// truncation. That is Stable-Baselines3's treatment of truncation (it adds gamma V(s_final) to the
// reward), written so the rewards stay the environment's.

#include <Eigen/Core>

#include <vector>

namespace shm::rl {

struct GaeResult {
  Eigen::VectorXf advantages;  ///< A_t
  Eigen::VectorXf returns;     ///< A_t + V(s_t), the value targets
};

/// For t = n-1 .. 0: next_t = ends[t] ? end_values[t] : (t+1 < n ? values[t+1] : last_value),
/// delta_t = r_t + gamma next_t - V_t, A_t = delta_t + gamma lambda (1 - ends[t]) A_{t+1}.
/// `last_value` is V of the state after the last step (unused when that step ended an episode).
/// Sums are formed in double. Throws core::Error("rl") when the lengths differ.
GaeResult computeGae(const Eigen::VectorXf& rewards, const Eigen::VectorXf& values, const std::vector<bool>& ends,
                     const Eigen::VectorXf& end_values, float last_value, double gamma, double lambda);

/// 1 - Var(returns - values) / Var(returns): 1 for a perfect critic, 0 for a constant one, negative
/// for one worse than a constant; NaN when the returns do not vary (as in SB3).
double explainedVariance(const Eigen::VectorXf& values, const Eigen::VectorXf& returns);

}  // namespace shm::rl
