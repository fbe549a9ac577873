#pragma once
// The PPO learner's settings (Table II; pieces the paper leaves out follow Stable-Baselines3 /
// CleanRL), owned by rl. Their rules are written once, in visitFields, over any reader with the
// calls of core::Checker: config reads them from the `ppo` section of a YAML file (naming file:line
// or the flag), validate() checks values built in code (naming its origin).

#include <limits>
#include <string>
#include <vector>

namespace shm::rl {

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
  // Learning from a teacher policy first (kickstarting, Schmitt et al. 2018): behaviour cloning on
  // the teacher's own surveys, then PPO with a cross-entropy to the teacher's action whose weight
  // decays linearly to 0. The teacher is named here and built by whoever builds the env (rl knows
  // no rule); the trainer is handed it.
  std::string teacher;                   ///< the teacher policy's name ("" = none: plain PPO)
  int bc_steps = 0;                      ///< env steps of the teacher's surveys cloned before PPO
  int bc_epochs = 10;                    ///< passes over those steps, in minibatches of `minibatch`
  double kickstart_coef = 0.0;           ///< weight of the teacher cross-entropy at PPO's first step
  int kickstart_steps = 0;               ///< PPO steps (all ranks) over which that weight falls to 0
};

/// Every field of `p` with its key and allowed range, through `r` (which may store a new value).
template <typename Reader>
void visitFields(Reader& r, PpoConfig& p) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  constexpr int maxInt = std::numeric_limits<int>::max();
  r.integers("hidden", p.hidden, 1, 65536);
  r.integer("buffer", p.buffer, 1, maxInt);
  r.integer("minibatch", p.minibatch, 1, maxInt);
  if (p.minibatch > p.buffer) r.fail("minibatch", "= " + std::to_string(p.minibatch) + " must not exceed ppo.buffer");
  r.number("learning_rate", p.learning_rate, 0.0, 1.0, true);
  r.boolean("anneal_lr", p.anneal_lr);
  r.number("gamma", p.gamma, 0.0, 1.0);
  r.number("clip", p.clip, 0.0, 1.0, true, true);
  r.integer("epochs", p.epochs, 1, 10000);
  r.number("gae_lambda", p.gae_lambda, 0.0, 1.0);
  r.number("entropy_coef", p.entropy_coef, 0.0, 10.0);
  r.number("value_coef", p.value_coef, 0.0, 100.0);
  r.number("value_clip", p.value_clip, 0.0, inf);
  r.number("max_grad_norm", p.max_grad_norm, 0.0, inf, true);
  r.number("adam_eps", p.adam_eps, 0.0, 1.0, true);
  r.number("target_kl", p.target_kl, 0.0, inf);
  r.number("total_episodes", p.total_episodes, 0.0, inf, true);
  r.string("teacher", p.teacher);
  r.integer("bc_steps", p.bc_steps, 0, 100000000);
  r.integer("bc_epochs", p.bc_epochs, 1, 10000);
  r.number("kickstart_coef", p.kickstart_coef, 0.0, 100.0);
  r.integer("kickstart_steps", p.kickstart_steps, 0, maxInt);
  if (p.teacher.empty() && (p.bc_steps > 0 || p.kickstart_coef > 0))
    r.fail("teacher", "is empty, but ppo.bc_steps or ppo.kickstart_coef asks for one (name a teacher, e.g. queue-aware)");
  if (p.kickstart_coef > 0 && p.kickstart_steps == 0)
    r.fail("kickstart_steps", "= 0 with ppo.kickstart_coef > 0: give the steps over which it decays (>= 1)");
}

/// The rules of visitFields applied to settings built in code: throws core::Error("config",
/// "<origin>: ppo.<key> = <value> ...") for the first value out of its range, worded as at load.
void validate(const PpoConfig& ppo, const std::string& origin = "settings");

}  // namespace shm::rl
