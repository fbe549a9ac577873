#pragma once
// The training log on disk: learning_curve.csv (one row per update: steps, the recent training
// episodes' means, the update's losses and diagnostics, its speed) and eval.csv (one row per greedy
// evaluation). Numbers are written with 9 significant digits; the last curve column, steps per
// second, is the only wall-clock figure. A resumed run keeps the rows of the updates its checkpoint
// holds and drops later ones (work the checkpoint does not remember, or half-written lines).

#include "rl/evaluate.hpp"
#include "rl/ppo.hpp"

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace shm::rl {

/// What the progress callback sees after each update, and what one curve row holds.
struct UpdateLog {
  std::int64_t update = 0;     ///< updates done (1 after the first)
  std::int64_t total_updates = 0;
  std::int64_t steps = 0;      ///< environment steps done (by all ranks)
  double mean_reward = 0;      ///< over the last 100 finished training episodes of each rank (NaN before the first)
  double mean_length = 0;
  std::map<std::string, double> info;  ///< the info_columns' means
  UpdateStats stats;
  double steps_per_second = 0; ///< of this update's rollout and optimisation together
  bool evaluated = false;      ///< whether `eval` holds a fresh evaluation
  EvalResult eval;
};

class TrainingLog {
public:
  /// Opens the curve and evaluation files in `dir`: rewritten from the header on a fresh run, cut
  /// back to the rows of updates <= keep_upto on resume. `info_columns` become mean_<key> columns.
  /// Throws core::Error("train") when a file cannot be written.
  TrainingLog(const std::filesystem::path& dir, const std::vector<std::string>& info_columns, bool resume,
              std::int64_t keep_upto);

  /// Appends the curve row of `log`.
  void update(const UpdateLog& log);
  /// Appends the evaluation row of `log` (log.evaluated), whose evaluation ran `episodes` episodes.
  void evaluation(const UpdateLog& log, int episodes);

  static std::filesystem::path curvePath(const std::filesystem::path& dir) { return dir / "learning_curve.csv"; }
  static std::filesystem::path evalPath(const std::filesystem::path& dir) { return dir / "eval.csv"; }

private:
  std::filesystem::path curve_, eval_;
  std::vector<std::string> info_columns_;
};

}  // namespace shm::rl
