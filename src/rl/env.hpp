#pragma once
// The environment interface the learner sees (OpenSpiel / Gymnasium style). The learner knows only
// this: a fixed-size float observation, a discrete action set with a validity mask, and per step a
// reward with the two ways an episode can end. Keeping terminated (the MDP reached an absorbing
// state) apart from truncated (a step limit cut the episode) matters for PPO: a truncated episode's
// value is bootstrapped from V(s_final) instead of being taken as zero.

#include <Eigen/Core>

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace shm::rl {

/// One observation: always observationSize() values, all finite.
using Observation = Eigen::VectorXf;
/// One flag per action, true where the action is allowed in the current state.
using ActionMask = std::vector<bool>;

/// What one step returns. After terminated or truncated the caller must reset() before stepping again.
struct StepResult {
  Observation observation;            ///< the next state (the final state when the episode ended)
  double reward = 0;                  ///< reward for the transition just taken
  bool terminated = false;            ///< an absorbing state was reached (no future reward)
  bool truncated = false;             ///< a step or time limit cut the episode short
  std::map<std::string, double> info; ///< environment-specific figures (e.g. "completion_time_s")
};

class Env {
public:
  virtual ~Env() = default;

  /// Starts a new episode. The same seed must give the same episode for the same actions.
  virtual Observation reset(std::uint64_t seed) = 0;
  /// Applies `action`, which must be valid under actionMask(); implementations throw core::Error otherwise.
  virtual StepResult step(int action) = 0;
  /// Valid actions in the current state: numActions() flags, at least one true.
  virtual ActionMask actionMask() const = 0;
  /// Length of every observation.
  virtual int observationSize() const = 0;
  /// Size of the discrete action set.
  virtual int numActions() const = 0;
};

}  // namespace shm::rl
