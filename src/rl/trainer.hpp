#pragma once
// The training loop behind shm_train: rollouts, PPO updates, periodic greedy evaluation and
// checkpoints. The files it writes are laid out by training_log.hpp (the curves) and
// policy_file.hpp (the policy), the ranks of a data-parallel run are kept together by
// data_parallel.hpp; the algorithm it drives (Collector, Ppo) is pure.
//
// Files in out_dir: learning_curve.csv (one row per update), eval.csv (one row per evaluation),
// checkpoint.shmnn (networks, Adam state and the trainer's counters, written atomically), policy.shmnn
// (the final actor and critic, the file `--policy ppo --model` loads). A resumed run continues from
// checkpoint.shmnn and ends with the same files as an uninterrupted run (timing columns aside).
//
// Checkpoints are written at the end, on a stop, every checkpoint_every steps and every
// checkpoint_every_s seconds of wall time (checked after each update, one update early when the
// next would end past the interval), so a killed run loses at most that much work while updates
// take about as long as the last one. An interrupt (a flag a signal handler sets) is looked at after each
// rollout and after each update: after a rollout the checkpoint holds the state before it (the
// resumed run collects that rollout again, drawing the same numbers; during the first rollout there
// is nothing to keep and no checkpoint is written), after an update the state after it. Where a
// checkpoint falls changes nothing in the run's results.
//
// Data-parallel training (TrainOptions::group with N ranks, data_parallel.hpp): every rank collects
// its own rollouts on its own env with rankSeed(seed, rank) and takes the same Adam step from the
// same parameters. opts.steps counts the steps of all ranks together. The logged figures are over
// all ranks; only rank 0 evaluates, calls the callback, writes files and returns the paths. With one
// rank (or no group) training is exactly the plain run.
//
// With a teacher (PpoConfig::teacher, TrainOptions::teacher): a fresh run first collects bc_steps of
// the teacher's own surveys (over all ranks; episodes of their own seed stream, so PPO's episodes
// are those of a run without cloning) and clones them (Ppo::clone), then every PPO rollout while
// kickstartCoef is above 0 carries the teacher's action per state for the loss's cross-entropy. A
// resumed run finds the cloned networks in its checkpoint and does not clone again.

#include "rl/ppo_config.hpp"
#include "rl/actor_critic.hpp"
#include "rl/collective.hpp"
#include "rl/env.hpp"
#include "rl/evaluate.hpp"
#include "rl/ppo.hpp"
#include "rl/training_log.hpp"

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace shm::rl {

struct TrainOptions {
  std::int64_t steps = 0;                 ///< environment steps, rounded up to whole rollouts of cfg.buffer
  std::uint64_t seed = 1;                 ///< every random draw of the run follows from it
  std::string out_dir;                    ///< created if missing
  std::int64_t checkpoint_every = 0;      ///< steps between checkpoints; 0 = none by steps
  double checkpoint_every_s = 300;        ///< wall-clock seconds between checkpoints; 0 = none by time
  std::function<double()> clock;          ///< monotonic seconds for checkpoint_every_s; empty = steady_clock
  const std::atomic<bool>* interrupt = nullptr;  ///< once true, stop with a checkpoint at the next rollout
                                                 ///< or update boundary (set by a signal handler)
  std::int64_t eval_every = 0;            ///< steps between greedy evaluations; 0 = only at the end
  int eval_episodes = 5;                  ///< episodes per evaluation; 0 = no evaluation
  bool resume = false;                    ///< continue from out_dir/checkpoint.shmnn
  std::vector<std::string> info_columns;  ///< env info keys averaged over recent episodes into the curve
                                          ///< (e.g. "completion_time_s")
  long eval_max_steps = 1000000;          ///< an evaluation episode longer than this is an error
  const Collective* group = nullptr;      ///< the ranks of a data-parallel run; null = this process alone
  Policy* teacher = nullptr;              ///< the policy cfg.teacher names, reading `env`'s state; required
                                          ///< when cfg.teacher is set
};

/// Return false to stop training after this update (a checkpoint is written first).
using TrainCallback = std::function<bool(const UpdateLog&)>;

struct TrainResult {
  std::int64_t updates = 0, steps = 0;
  bool stopped = false;        ///< the callback or the interrupt stopped training before the step budget
  EvalResult last_eval;        ///< the final evaluation (empty when eval_episodes is 0 or stopped early)
  std::string policy_path, checkpoint_path, curve_path;
  nn::Vec<float> final_params;  ///< flatParams() of the trained networks (the same on every rank)
  bool cloned = false;          ///< behaviour cloning ran in this invocation (a fresh run with bc_steps > 0)
  CloneStats clone;             ///< what it did
};

/// Trains a PPO actor-critic on `env` for opts.steps steps; on a stop, `updates` and `steps` are those
/// the checkpoint holds. Throws core::Error on bad options, an
/// unreadable or mismatched checkpoint on resume (another architecture, a corrupt file, another seed,
/// another number of ranks), unwritable output, or ranks whose parameters diverged.
TrainResult train(Env& env, const PpoConfig& cfg, const TrainOptions& opts, const TrainCallback& callback = {});

}  // namespace shm::rl
