#pragma once
// Whole episodes under a fixed policy: the learner's evaluation (greedy PPO) and the baselines'
// figures, with episode seeds derived from one base seed so every evaluation sees the same episodes.

#include "rl/env.hpp"
#include "rl/policy.hpp"

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace shm::rl {

/// One finished episode: its return, its length and the info of its last step.
struct EpisodeRecord {
  double reward = 0;
  int length = 0;
  std::map<std::string, double> info;
};

struct EvalResult {
  std::vector<EpisodeRecord> episodes;
  double mean_reward = 0;
  double mean_length = 0;
};

/// Runs `episodes` episodes of `policy` on `env`, episode i reset with deriveSeed(seed, Eval, i) and
/// the policy drawing from its own stream. Each episode must end within `max_steps` steps (core::Error
/// otherwise), since a greedy policy can loop forever in an env without a step limit.
EvalResult runEpisodes(Env& env, Policy& policy, int episodes, std::uint64_t seed, long max_steps = 1000000);

}  // namespace shm::rl
