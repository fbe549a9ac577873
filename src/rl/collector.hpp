#pragma once
// The training side of the environment: steps the env with the current policy into a rollout
// buffer, carries the unfinished episode across updates, and keeps the last 100 finished episodes'
// figures (SB3's ep_info_buffer) for the logs. Its state is small on purpose: the current episode is
// its seed plus the actions taken so far, so a checkpoint stores those and restore() rebuilds the
// env's exact state by replaying them (the env is deterministic per seed, which the conformance check
// tests). Evaluation episodes use the same env in between; restore() puts the training episode back.

#include "rl/ppo_config.hpp"
#include "rl/actor_critic.hpp"
#include "rl/buffer.hpp"
#include "rl/env.hpp"
#include "rl/evaluate.hpp"
#include "rl/policy.hpp"

#include <cstdint>
#include <deque>
#include <string>
#include <vector>

namespace shm::rl {

class Collector {
public:
  static constexpr std::size_t kWindow = 100;  ///< finished episodes kept for the mean figures

  /// Episode k of training is reset with deriveSeed(seed, Episode, k).
  explicit Collector(std::uint64_t seed) : seed_(seed) {}

  /// Resets `env` to the current episode's seed and replays its recorded actions; the first call
  /// starts episode 0. Throws core::Error("rl") when the replay ends early (a non-deterministic env).
  void restore(Env& env);
  /// Fills `buf` (cleared first) with buf.capacity() steps sampled from `model` on `env`, starting
  /// episodes as needed, then finishes it by GAE with cfg.gamma and cfg.gae_lambda. A truncated
  /// episode's last step bootstraps from V(s_final). restore() must have run since `env` was last used
  /// elsewhere; `rng` drives the action sampling. With a `teacher` (a policy reading the same env's
  /// state) every step also stores the teacher's action in that state; with `teacher_acts` that
  /// action is the one taken (the teacher's own surveys, for behaviour cloning), else the model's.
  void collect(Env& env, const ActorCritic<float>& model, RolloutBuffer& buf, const PpoConfig& cfg,
               core::Rng& rng, Policy* teacher = nullptr, bool teacher_acts = false);

  /// The last kWindow finished episodes, oldest first.
  const std::deque<EpisodeRecord>& recent() const { return recent_; }
  /// Mean return / length over recent(); NaN before the first episode ends.
  double meanReward() const;
  double meanLength() const;
  /// Mean of info[key] over the recent episodes whose last step reported it; NaN if none did.
  double meanInfo(const std::string& key) const;
  std::int64_t steps() const { return steps_; }
  std::int64_t episodesFinished() const { return std::int64_t(episode_); }

  /// Everything needed to continue bit for bit, as bytes (for a checkpoint).
  std::string saveState() const;
  /// Inverse of saveState(); the env must then be restore()d. Throws core::Error("rl") on bad bytes.
  void loadState(const std::string& bytes);

private:
  std::uint64_t seed_;
  std::uint64_t episode_ = 0;  // index of the current episode = episodes finished
  std::vector<int> actions_;   // taken so far in the current episode
  double reward_ = 0;          // return so far in the current episode
  std::int64_t steps_ = 0;     // total training steps
  std::deque<EpisodeRecord> recent_;
  bool live_ = false;          // whether obs_ is the env's current observation
  Observation obs_;
};

}  // namespace shm::rl
