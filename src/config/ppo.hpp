#pragma once
// PPO learner (Table II; pieces the paper leaves out follow Stable-Baselines3 / CleanRL).

#include <vector>

namespace shm::config {

struct PpoConfig {
  std::vector<int> hidden = {256, 256};  ///< hidden layer widths, ReLU (Table II)
  int buffer = 3072;                     ///< rollout steps per update (Table II "relay memory")
  int minibatch = 768;                   ///< (Table II)
  double learning_rate = 1e-4;           ///< (Table II)
  bool anneal_lr = false;                ///< linear decay to 0 over training
  double gamma = 0.99;                   ///< discount (Table II)
  double clip = 0.2;                     ///< surrogate clip range (Table II)
  int epochs = 20;                       ///< passes over the buffer per update (Table II)
  double gae_lambda = 0.95;              ///< SB3 default
  double entropy_coef = 0.0;             ///< SB3 default
  double value_coef = 0.5;               ///< SB3 default
  double value_clip = 0.0;               ///< 0 = no value clipping
  double max_grad_norm = 0.5;            ///< global gradient-norm clip (SB3)
  double adam_eps = 1e-5;                ///< (CleanRL)
  double target_kl = 0.0;                ///< early stop of an update's epochs; 0 = off
  double total_episodes = 5e5;           ///< the paper's training length (Table II)
};

}  // namespace shm::config
