#pragma once
// A PPO training run as shm_train starts it (Sec. V, Table II): the run's arguments as the user gave
// them, checked, turned into settings, env options and trainer options, and kept with the run in
// DIR/train_args.txt, so a resume continues with the very same settings. A resume of a run killed
// before its first checkpoint starts it again from those settings (restart()).

#include "experiment/settings.hpp"
#include "experiment/env_factory.hpp"
#include "experiment/training_folder.hpp"
#include "rl/trainer.hpp"

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace shm::experiment {

/// The options that decide what is trained, as given on the command line (empty = the default).
/// They are stored with the run and must match on resume.
struct TrainingArgs {
  std::string config;            ///< YAML config path (empty: built-in defaults)
  std::string steps;             ///< environment steps to train, all ranks together
  std::string seed;              ///< master seed (empty: the config's)
  std::string net;               ///< SUMO net (empty: config, else the shipped bridge)
  std::map<std::string, std::string> settings;  ///< run-spec settings (run_spec.hpp) by flag, --detector aside
  std::string detector;          ///< detect.detector, or a comma list: one env per detector, episodes mixed
  std::string traffic = "recorded";  ///< recorded | per-episode | continuing
  std::string record = "3600";       ///< simulated seconds recorded for traffic "recorded"
  std::string mix;                   ///< traffic mix (traffic_mix.hpp), with traffic "recorded"; empty: none
  std::vector<std::string> bridges;  ///< more bridges: each a YAML file laid over the run's config (its net, camera, ...)
  std::vector<std::string> set;      ///< KEY=VALUE config overrides
  std::string checkpoint_every;      ///< steps between checkpoints (empty: none by steps)
  std::string eval_every;            ///< steps between evaluations (empty: a tenth of the run)
  std::string eval_episodes = "5";   ///< episodes per evaluation

  /// Canonical flag/value tokens (paths absolute), as stored in train_args.txt.
  std::vector<std::string> tokens() const;
  /// Inverse of tokens(); core::Error("--resume") naming `file` on a token it does not know.
  static TrainingArgs fromTokens(const std::vector<std::string>& tokens, const std::string& file);
};

/// Where the run lives and how this invocation treats it.
struct RunPlace {
  std::string out;     ///< --out (a new run)
  std::string resume;  ///< --resume (an existing run; --out, if given, must name the same folder)
  std::string out_name = "--out";        ///< what errors call `out` (Python: its argument's name)
  std::string resume_name = "--resume";  ///< what errors call `resume`
};

class TrainingRun {
public:
  /// Checks the arguments, reconciles them with a resumed run's stored ones, loads the settings and
  /// fills the trainer's options for `ranks` processes (this one is `rank`). Every failure is a
  /// core::Error whose `where` is the flag at fault ("--steps", "--resume", ...). Writes nothing.
  TrainingRun(const TrainingArgs& given, const RunPlace& place, double checkpoint_every_s, int ranks, int rank);

  /// Creates and locks the folder (TrainingFolder::open) and stores the arguments (atomically)
  /// unless the run is a resume.
  void store();

  /// The settings of the first bridge with the first detector (the PPO settings of the run).
  const Settings& settings() const { return settings_; }
  const std::string& net() const { return net_; }
  /// Every bridge of the run with its settings per detector: --net with --config first, then each
  /// --bridge (its file's keys over --config, the flags over both), all trained as one mix.
  const std::vector<MixBridge>& bridges() const { return bridges_; }
  const EnvOptions& envOptions() const { return env_; }
  /// The trainer's options (group and interrupt left for the caller to set).
  rl::TrainOptions& trainOptions() { return train_; }
  const std::filesystem::path& dir() const { return dir_; }
  /// Steps of the run rounded up to whole updates of all ranks, and the steps of one update.
  long long roundedSteps() const { return rounded_; }
  long long updateSteps() const { return batch_; }
  /// A --resume that found no checkpoint: the run starts again from its stored settings.
  bool restart() const { return restart_; }

  static constexpr const char* kArgsFile = TrainingFolder::kArgsFile;

private:
  TrainingArgs args_;
  std::filesystem::path dir_;
  std::optional<TrainingFolder> folder_;  ///< checked, and locked, before anything is built
  Settings settings_;
  std::string net_;
  std::vector<MixBridge> bridges_;
  EnvOptions env_;
  rl::TrainOptions train_;
  long long rounded_ = 0, batch_ = 0;
  bool restart_ = false;
};

/// Parses a whole number >= min given for `flag`; core::Error(flag) otherwise.
long long parseCount(const std::string& v, const std::string& flag, long long min);
/// Parses a finite number of seconds, > 0 or (allow_zero) >= 0, given for `flag`; core::Error(flag) otherwise.
double parseSeconds(const std::string& v, const std::string& flag, bool allow_zero);

}  // namespace shm::experiment
