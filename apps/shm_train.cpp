// shm_train: trains the PPO inspection policy (Sec. V, Table II) on a bridge with traffic. Settings
// come from --config plus flags; rl::train writes learning_curve.csv, eval.csv, checkpoint.shmnn
// (atomically, every --checkpoint-every-s seconds of wall time, default 300, every --checkpoint-every
// steps if given, and at the end) and policy.shmnn into --out. The settings of a run are kept in
// DIR/train_args.txt, so `shm_train --resume DIR` continues it with the same settings and ends with
// the same files as an uninterrupted run (timing columns aside); the stored settings include the
// evaluation schedule and the step schedule of checkpoints. A run killed before its first checkpoint
// is started again from its stored settings. SIGINT and SIGTERM (or --stop-after) stop at the end of
// the current rollout or update with a checkpoint; the exit code is then 128 + the signal's number.
//
// Traffic (--traffic): "recorded" (default) runs SUMO once, records --traffic-record simulated
// seconds after warm-up and replays that loop, each episode from an offset its seed fixes: the env
// stays deterministic per episode seed (the trainer's resume and its evaluation interleaving replay
// episodes) and SUMO leaves the training loop. "per-episode" starts a fresh simulation each episode
// (exact but pays the warm-up every time); "continuing" shares one live simulation between episodes
// (live, but no longer deterministic, so resume and evaluation replay are not exact).
//
// One policy for several settings that cannot share an env: --detector canny,cnn builds an env per
// detector and --bridge CONFIG (repeatable) one per further bridge, its file's keys (net, camera,
// cracks) laid over --config; each episode's seed picks one env (rl/env_mix.hpp), so every episode
// is still one seed's, in inverse proportion to the env's cells (about equal training steps each).
//
// `mpirun -np N shm_train ...` trains data-parallel (rl/trainer.hpp): each rank its own env and SUMO
// and seed; --steps counts all ranks' steps; only rank 0 prints and writes files.

#include "core/error.hpp"
#include "core/number_text.hpp"
#include "core/progress.hpp"
#include "detect/detector.hpp"
#include "dist/communicator.hpp"
#include "dist/training_group.hpp"
#include "experiment/run_spec.hpp"
#include "experiment/teacher.hpp"
#include "experiment/training_run.hpp"

#include "cli.hpp"

#include <CLI/CLI.hpp>

#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <optional>

#include <unistd.h>

using namespace shm;

namespace {

// Set by the handler, read by the trainer between rollouts and updates (lock-free: async-signal-safe).
std::atomic<bool> g_stop{false};
std::atomic<int> g_signal{0};
static_assert(std::atomic<bool>::is_always_lock_free && std::atomic<int>::is_always_lock_free);
extern "C" void onStopSignal(int sig) {
  g_signal = sig;
  g_stop = true;
}

void addRunFlags(CLI::App& app, experiment::TrainingArgs& a) {
  app.add_option("--config", a.config, "YAML config (default: built-in paper defaults, see configs/default.yaml)");
  app.add_option("--steps", a.steps, "environment steps to train (rounded up to whole rollouts of ppo.buffer)");
  app.add_option("--seed", a.seed, "master seed (default: config seed); evaluation episodes use their own seeds");
  app.add_option("--net", a.net, "SUMO network (.net.xml); default: the shipped bridge, " + experiment::shippedNet());
  for (const experiment::RunSetting& s : experiment::runSettings()) {
    const bool detector = &s == experiment::findRunSetting("--detector");
    app.add_option(s.flag, detector ? a.detector : a.settings[s.flag],
                   experiment::helpText(s) + (detector ? "; or a list, e.g. canny,canny,cnn: an env per entry, each "
                                                         "episode in one (canny is the fast one for training)"
                                                       : ""));
  }
  app.add_option("--traffic", a.traffic, "recorded (default) | per-episode | continuing, see --help text above");
  app.add_option("--traffic-record", a.record, "simulated seconds of traffic recorded for --traffic recorded (default 3600)");
  app.add_option("--mix", a.mix, "train on a traffic mix, one recording each, e.g. none,low,high,jam,high+i4,c2 (cN: N cars, +iN: N incidents)");
  app.add_option("--bridge", a.bridges,
                 "train on another bridge too: a YAML config (e.g. configs/highway_bridge.yaml) laid over --config, "
                 "naming its net (repeatable; each episode's seed picks a bridge)");
  app.add_option("--set", a.set, "config override KEY=VALUE, e.g. --set ppo.epochs=10 (repeatable)");
  app.add_option("--checkpoint-every", a.checkpoint_every, "steps between checkpoints (default: none by steps)");
  app.add_option("--eval-every", a.eval_every, "steps between greedy evaluations (default: a tenth of --steps)");
  app.add_option("--eval-episodes", a.eval_episodes, "episodes per evaluation, 0 = none (default 5)");
}

std::string fmt(double v, int digits = 1) { return std::isfinite(v) ? core::fixed(v, digits) : "-"; }

/// The run's set-up on stderr: the bridge and its grid, the mix of envs, the steps.
void describe(experiment::TrainingRun& run, const experiment::MixBundle& mix, double setup_s, int ranks) {
  const env::InspectionEnv& env = *mix.members.front().env;
  const experiment::Settings& settings = run.settings();
  const deck::Grid& g = env.deck().grid;
  std::fprintf(stderr, "shm_train: %s, grid %dx%d of %.0f m, %d surveyable cells, observation %d, detector %s, "
                       "density %s, traffic %s",
               run.net().c_str(), g.cols, g.rows, g.cell_m, env.deck().surveyableCount(), env.observationSize(),
               config::toString(settings.detect.kind), config::toString(settings.traffic.density),
               experiment::toString(run.envOptions().traffic));
  if (const auto& rec = mix.members.front().recording)
    std::fprintf(stderr, " (%.0f s recorded, %.1f vehicles on the deck on average, in %.1f s)",
                 double(rec->frames()) * rec->stepLength(), rec->meanVehicles(), setup_s);
  std::fprintf(stderr, "\n");
  for (std::size_t b = 1; b < run.bridges().size(); ++b) {
    const deck::Grid& bg = mix.bridge(b).env->deck().grid;
    std::fprintf(stderr, "shm_train: and %s, grid %dx%d of %.0f m\n", run.bridges()[b].net.c_str(), bg.cols, bg.rows,
                 bg.cell_m);
  }
  if (mix.members.size() > 1) {
    std::string shares;
    for (std::size_t m = 0; m < mix.members.size(); ++m)
      shares += (m ? ", " : "") + core::significant(100.0 * mix.env->share(m), 3) + " %";
    std::fprintf(stderr, "shm_train: %zu envs (bridges x detectors), each episode's seed picks one: %s of the episodes\n",
                 mix.members.size(), shares.c_str());
  }
  std::fprintf(stderr, "shm_train: %lld steps in rollouts of %lld -> %s%s\n", run.roundedSteps(), run.updateSteps(),
               run.dir().c_str(), run.trainOptions().resume ? " (resuming)" : "");
  if (ranks > 1) std::fprintf(stderr, "shm_train: data-parallel over %d ranks\n", ranks);
}

}  // namespace

int main(int argc, char** argv) {
  dist::Communicator comm(argc, argv);
  const bool root = comm.rank() == 0;
  CLI::App app{"shm_train: PPO training of the UAV inspection policy on a bridge with SUMO traffic (SHM-Traffic)"};
  app.set_version_flag("--version", "shm_train " SHM_VERSION);
  experiment::TrainingArgs args;
  addRunFlags(app, args);
  experiment::RunPlace place;
  std::string stopAfter, checkpointSeconds = core::significant(rl::TrainOptions{}.checkpoint_every_s, 6);
  bool quiet = false;
  app.add_option("--out", place.out, "output directory (learning_curve.csv, eval.csv, checkpoint.shmnn, policy.shmnn)");
  app.add_option("--resume", place.resume, "continue the run in DIR from its checkpoint, with its stored settings");
  app.add_option("--stop-after", stopAfter,
                 "stop with a checkpoint once this invocation has trained this many steps (continue with --resume)");
  app.add_option("--checkpoint-every-s", checkpointSeconds,
                 "wall-clock seconds between checkpoints, 0 = none by time (default " + checkpointSeconds +
                     "; not stored with the run)");
  app.add_flag("--quiet", quiet, "no progress lines");
  if (auto code = apps::parse(app, argc, argv, "shm_train")) return *code;
  quiet = quiet || !root;
  bool running = false;  // past the checks every rank makes alike: a failure now is one rank's alone

  const int code = apps::guard("shm_train", [&] {
    const double every_s = experiment::parseSeconds(checkpointSeconds, "--checkpoint-every-s", true);
    experiment::TrainingRun run(args, place, every_s, comm.size(), comm.rank());
    rl::TrainOptions& topts = run.trainOptions();
    const dist::TrainingGroup group(comm);
    topts.group = &group;
    topts.interrupt = &g_stop;
    const long long stopAfterSteps = stopAfter.empty() ? 0 : experiment::parseCount(stopAfter, "--stop-after", 1);

    // Flags checked: build the env (this reads the net and starts SUMO, which may still reject
    // them), and only then write into the output directory.
    detect::setImageThreads(1);  // one core: the machine is shared, and the speed figures assume it
    running = true;
    const auto t0 = std::chrono::steady_clock::now();
    auto seconds = [&t0] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
    experiment::MixBundle mix = experiment::makeEnvMix(run.bridges(), run.envOptions());
    std::optional<experiment::MixTeacher> teacher;
    if (!run.settings().ppo.teacher.empty()) {
      teacher.emplace(run.settings().ppo.teacher, mix);
      topts.teacher = &*teacher;
    }
    if (root) run.store();
    const std::string dir = run.dir().string();
    const long long rounded = run.roundedSteps(), buffer = run.updateSteps();
    if (run.restart() && root)  // said even with --quiet: the user asked to continue and gets a fresh start
      std::fprintf(stderr, "shm_train: no checkpoint in '%s' yet: starting the run again from its stored settings\n",
                   dir.c_str());
    if (!quiet) describe(run, mix, seconds(), comm.size());

    std::signal(SIGINT, onStopSignal);
    std::signal(SIGTERM, onStopSignal);
    std::optional<core::Progress> progress;
    std::int64_t firstSteps = -1;
    double lastEval = NAN;
    bool planned = false;  // --stop-after reached
    auto callback = [&](const rl::UpdateLog& log) {
      if (!progress) {
        // On resume the bar covers the remaining work, so its ETA is right from the first update.
        firstSteps = log.steps - buffer;
        progress.emplace("train", double(rounded - firstSteps), quiet);
      }
      if (log.evaluated) {
        lastEval = log.eval.mean_reward;
        if (!quiet)
          std::fprintf(stderr, "%seval at step %lld: mean reward %s, mean length %s over %zu episodes\n",
                       isatty(2) ? "\n" : "", (long long)log.steps, fmt(log.eval.mean_reward).c_str(),
                       fmt(log.eval.mean_length).c_str(), log.eval.episodes.size());
      }
      const auto it = log.info.find("completion_time_s");
      progress->update(double(log.steps - firstSteps),
                       "step " + std::to_string(log.steps) + "/" + std::to_string(rounded) + "  reward " +
                           fmt(log.mean_reward) + "  time " + fmt(it == log.info.end() ? NAN : it->second, 0) +
                           " s  eval " + fmt(lastEval) + "  " + fmt(log.steps_per_second, 0) + " steps/s");
      if (stopAfterSteps > 0 && log.steps - firstSteps >= stopAfterSteps) planned = true;
      return !planned;
    };
    const rl::TrainResult res = rl::train(*mix.env, run.settings().ppo, topts, callback);
    if (progress) progress->finish();
    if (res.cloned && !quiet)
      std::fprintf(stderr, "shm_train: cloned %s on %d of its steps per rank, %d epochs: cross-entropy %s -> %s, "
                           "agreement %s, value loss %s\n",
                   run.settings().ppo.teacher.c_str(), res.clone.samples, res.clone.epochs,
                   fmt(res.clone.first_cross_entropy, 3).c_str(), fmt(res.clone.cross_entropy, 3).c_str(),
                   fmt(res.clone.agreement, 3).c_str(), fmt(res.clone.value_loss, 3).c_str());
    if (res.stopped) {
      std::fprintf(stderr, "shm_train: stopped at step %lld after %s; continue with: shm_train --resume %s\n",
                   (long long)res.steps, core::formatDuration(seconds()).c_str(), dir.c_str());
      return planned ? 0 : 128 + g_signal.load();
    }
    if (!quiet)
      std::fprintf(stderr, "shm_train: %lld steps, %lld updates in %s; final eval mean reward %s; wrote %s\n",
                   (long long)res.steps, (long long)res.updates, core::formatDuration(seconds()).c_str(),
                   res.last_eval.episodes.empty() ? "-" : fmt(res.last_eval.mean_reward).c_str(),
                   res.policy_path.c_str());
    return 0;
  }, [&] { return root || running; });
  // A rank that failed alone would leave the others waiting in the next all-reduce.
  if (code != 0 && code < 128 && running && comm.size() > 1) comm.abort(code);
  return code;
}
