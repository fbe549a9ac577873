#pragma once
// Policy files: a trained actor and critic in the SHMNN format (nn/param_file.hpp), without optimiser
// state. The trainer writes one at the end of a run (policy.shmnn); `shm_cosim --policy ppo --model`
// and the Python bindings load one. Inference needs only this file, not the trainer.

#include "rl/actor_critic.hpp"

#include <string>
#include <vector>

namespace shm::rl {

/// Writes the actor and critic to `path` atomically (SHMNN format, no optimiser state).
void savePolicy(const std::string& path, const ActorCritic<float>& model);
/// Loads a policy file into networks for the given sizes; core::Error("model") when the file's
/// architecture differs or the file is corrupt.
ActorCritic<float> loadPolicy(const std::string& path, int obs_size, int num_actions, const std::vector<int>& hidden);

}  // namespace shm::rl
