#include "rl/policy_file.hpp"

#include "core/rng.hpp"
#include "nn/param_file.hpp"

namespace shm::rl {

void savePolicy(const std::string& path, const ActorCritic<float>& model) {
  nn::saveModel<float>(path, {&model.actor(), &model.critic()});
}

ActorCritic<float> loadPolicy(const std::string& path, int obs_size, int num_actions, const std::vector<int>& hidden) {
  core::Rng unused(0);  // the weights are overwritten by the file
  ActorCritic<float> model(obs_size, num_actions, hidden, unused);
  nn::loadModel<float>(path, {&model.actor(), &model.critic()});
  return model;
}

}  // namespace shm::rl
