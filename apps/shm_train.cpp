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
// `mpirun -np N shm_train ...` trains data-parallel (rl/trainer.hpp): each rank runs its own env and
// SUMO with its own seed, --steps counts all ranks' steps, and only rank 0 prints and writes files.

#include "core/error.hpp"
#include "core/progress.hpp"
#include "detect/detector.hpp"
#include "dist/communicator.hpp"
#include "dist/training_group.hpp"
#include "experiment/env_factory.hpp"
#include "rl/seeds.hpp"
#include "rl/trainer.hpp"

#include "cli.hpp"

#include <CLI/CLI.hpp>

#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>

#include <unistd.h>

using namespace shm;
namespace fs = std::filesystem;

namespace {

const char* kDefaultNet = SHM_SOURCE_DIR "/sumo_scenarios/bridge/bridge.net.xml";
const char* kArgsFile = "train_args.txt";

// Set by the handler, read by the trainer between rollouts and updates (a lock-free atomic store is
// async-signal-safe).
std::atomic<bool> g_stop{false};
std::atomic<int> g_signal{0};
static_assert(std::atomic<bool>::is_always_lock_free && std::atomic<int>::is_always_lock_free);
extern "C" void onSignal(int sig) {
  g_signal = sig;
  g_stop = true;
}

int fail(const std::string& msg) { return apps::fail("shm_train", msg); }

/// The options that decide what is trained. They are stored with the run and must match on resume.
struct RunArgs {
  std::string config, net, density, cars, cracks, false_cracks, detector, traffic = "recorded";
  std::string seed, steps, record = "3600";
  std::string checkpoint_every, eval_every, eval_episodes = "5";  // the schedule: stored, so a resume keeps it
  std::vector<std::string> set;  // key=value config overrides

  void addTo(CLI::App& app) {
    app.add_option("--config", config, "YAML config (default: built-in paper defaults, see configs/default.yaml)");
    app.add_option("--steps", steps, "environment steps to train (rounded up to whole rollouts of ppo.buffer)");
    app.add_option("--seed", seed, "master seed (default: config seed); evaluation episodes use their own seeds");
    app.add_option("--net", net, "SUMO network (.net.xml); default: the shipped 800 m x 600 m bridge");
    app.add_option("--density", density, "traffic density none|low|medium|high");
    app.add_option("--cars", cars, "keep exactly N vehicles on the deck (paper: 2)");
    app.add_option("--cracks", cracks, "real cracks per episode");
    app.add_option("--false-cracks", false_cracks, "false cracks per episode");
    app.add_option("--detector", detector, "canny|cnn (canny is the fast one for training)");
    app.add_option("--traffic", traffic, "recorded (default) | per-episode | continuing, see --help text above");
    app.add_option("--traffic-record", record, "simulated seconds of traffic recorded for --traffic recorded (default 3600)");
    app.add_option("--set", set, "config override KEY=VALUE, e.g. --set ppo.epochs=10 (repeatable)");
    app.add_option("--checkpoint-every", checkpoint_every, "steps between checkpoints (default: none by steps)");
    app.add_option("--eval-every", eval_every, "steps between greedy evaluations (default: a tenth of --steps)");
    app.add_option("--eval-episodes", eval_episodes, "episodes per evaluation, 0 = none (default 5)");
  }

  /// Canonical flag/value tokens (paths absolute), as stored in train_args.txt.
  std::vector<std::string> tokens() const {
    std::vector<std::string> t;
    auto put = [&](const char* flag, const std::string& v) {
      if (!v.empty()) t.insert(t.end(), {flag, v});
    };
    auto absPath = [](const std::string& p) { return p.empty() ? p : fs::absolute(p).lexically_normal().string(); };
    put("--config", absPath(config));
    put("--steps", steps);
    put("--seed", seed);
    put("--net", absPath(net));
    put("--density", density);
    put("--cars", cars);
    put("--cracks", cracks);
    put("--false-cracks", false_cracks);
    put("--detector", detector);
    put("--traffic", traffic);
    put("--traffic-record", record);
    for (const std::string& s : set) put("--set", s);
    put("--checkpoint-every", checkpoint_every);
    put("--eval-every", eval_every);
    put("--eval-episodes", eval_episodes);
    return t;
  }
};

std::string joined(const std::vector<std::string>& t) {
  std::string s;
  for (const std::string& x : t) s += (s.empty() ? "" : " ") + x;
  return s;
}

std::vector<std::string> readArgsFile(const fs::path& path) {
  std::ifstream in(path);
  if (!in) throw core::Error("--resume", "no run to resume: cannot read '" + path.string() + "'");
  std::vector<std::string> t;
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) t.push_back(line);
  return t;
}

void writeArgsFile(const fs::path& path, const std::vector<std::string>& t) {
  const fs::path tmp = path.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::trunc);
    for (const std::string& x : t) out << x << "\n";
    if (!out) throw core::Error("--out", "cannot write '" + tmp.string() + "'");
  }
  fs::rename(tmp, path);
}

long long parseCount(const std::string& v, const std::string& flag, long long min) {
  char* end = nullptr;
  errno = 0;
  const long long n = std::strtoll(v.c_str(), &end, 10);
  if (v.empty() || *end != '\0' || errno != 0 || n < min)
    throw core::Error(flag, "'" + v + "' must be an integer >= " + std::to_string(min));
  return n;
}

std::string fmt(double v, int digits = 1) {
  if (!std::isfinite(v)) return "-";
  char b[32];
  std::snprintf(b, sizeof b, "%.*f", digits, v);
  return b;
}

}  // namespace

int main(int argc, char** argv) {
  std::signal(SIGPIPE, SIG_IGN);  // a closed stderr pipe is a write error, not a silent death
  dist::Communicator comm(argc, argv);
  const bool root = comm.rank() == 0;
  CLI::App app{"shm_train: PPO training of the UAV inspection policy on a bridge with SUMO traffic (SHM-Traffic)"};
  app.set_version_flag("--version", "shm_train " SHM_VERSION);
  RunArgs run;
  run.addTo(app);
  std::string out, resume, stopAfter, checkpointSeconds = "300";
  bool quiet = false;
  app.add_option("--out", out, "output directory (learning_curve.csv, eval.csv, checkpoint.shmnn, policy.shmnn)");
  app.add_option("--resume", resume, "continue the run in DIR from its checkpoint, with its stored settings");
  app.add_option("--stop-after", stopAfter,
                 "stop with a checkpoint once this invocation has trained this many steps (continue with --resume)");
  app.add_option("--checkpoint-every-s", checkpointSeconds,
                 "wall-clock seconds between checkpoints, 0 = none by time (default 300; not stored with the run)");
  app.add_flag("--quiet", quiet, "no progress lines");
  if (auto code = apps::parse(app, argc, argv, "shm_train")) return *code;
  quiet = quiet || !root;
  bool running = false;  // past the checks every rank makes alike: a failure now is one rank's alone

  try {
    // Where the run lives, and which settings it has.
    if (!resume.empty() && !out.empty() &&
        fs::absolute(resume).lexically_normal() != fs::absolute(out).lexically_normal())
      return fail("--out: '" + out + "' differs from --resume '" + resume + "' (a resumed run stays in its directory)");
    const fs::path dir = resume.empty() ? fs::path(out) : fs::path(resume);
    if (dir.empty()) return fail("--out: an output directory is required");
    std::vector<std::string> tokens = run.tokens();
    if (!resume.empty()) {
      if (!fs::is_directory(dir)) return fail("--resume: '" + resume + "' is not a directory");
      const std::vector<std::string> stored = readArgsFile(dir / kArgsFile);
      // Flags given with --resume must repeat the stored ones (the defaults of --traffic and
      // --traffic-record aside, which a bare `--resume DIR` also carries).
      RunArgs defaults;
      const bool bare = tokens == defaults.tokens();
      if (!bare && tokens != stored)
        return fail("--resume: '" + resume + "' was trained with: " + joined(stored) + " (given: " + joined(tokens) + ")");
      RunArgs again;
      CLI::App re;
      again.addTo(re);
      std::vector<std::string> rev(stored.rbegin(), stored.rend());
      try {
        re.parse(rev);
      } catch (const CLI::ParseError& e) {
        return fail("--resume: bad '" + (dir / kArgsFile).string() + "': " + e.what());
      }
      run = again;
      tokens = run.tokens();
    } else if (fs::exists(dir / "checkpoint.shmnn")) {
      return fail("--out: '" + out + "' already holds a training run; continue it with --resume " + out +
                  " or choose another directory");
    }

    if (run.steps.empty()) return fail("--steps: required (environment steps to train)");
    const long long steps = parseCount(run.steps, "--steps", 1);
    std::vector<config::Override> o;
    if (!run.seed.empty()) o.push_back({"seed", std::to_string(parseCount(run.seed, "--seed", 0)), "--seed"});
    if (!run.density.empty()) o.push_back({"traffic.density", run.density, "--density"});
    if (!run.cars.empty()) o.push_back({"traffic.fixed_count", run.cars, "--cars"});
    if (!run.cracks.empty()) o.push_back({"cracks.count", run.cracks, "--cracks"});
    if (!run.false_cracks.empty()) o.push_back({"cracks.false_count", run.false_cracks, "--false-cracks"});
    if (!run.detector.empty()) o.push_back({"detect.detector", run.detector, "--detector"});
    for (const std::string& kv : run.set) {
      const size_t eq = kv.find('=');
      if (eq == std::string::npos || eq == 0) return fail("--set: '" + kv + "' must be KEY=VALUE");
      o.push_back({kv.substr(0, eq), kv.substr(eq + 1), "--set " + kv.substr(0, eq)});
    }
    if (!run.config.empty() && !fs::is_regular_file(run.config))
      return fail("--config: cannot read '" + run.config + "'");
    const config::Settings settings = config::loadSettings(run.config, o);
    std::string net = run.net.empty() ? (settings.net.empty() ? kDefaultNet : settings.net) : run.net;
    if (!fs::is_regular_file(net)) return fail("--net: cannot read '" + net + "'");
    experiment::EnvOptions envOpts;
    try {
      envOpts.traffic = experiment::parseTrafficMode(run.traffic);
    } catch (const core::Error& e) {
      return fail("--traffic: '" + run.traffic + "' must be one of recorded, per-episode, continuing");
    }
    {
      char* end = nullptr;
      envOpts.record_s = std::strtod(run.record.c_str(), &end);
      if (run.record.empty() || *end != '\0' || !(envOpts.record_s > 0))
        return fail("--traffic-record: '" + run.record + "' must be a positive number of seconds");
    }
    envOpts.traffic_seed = rl::rankSeed(settings.seed, comm.rank());

    const long long buffer = (long long)settings.ppo.buffer * comm.size();  // steps of one update, all ranks
    const long long rounded = (steps + buffer - 1) / buffer * buffer;
    rl::TrainOptions topts;
    topts.steps = steps;
    topts.seed = settings.seed;
    topts.out_dir = dir.string();
    topts.resume = !resume.empty();
    topts.checkpoint_every = run.checkpoint_every.empty() ? 10 * buffer : parseCount(run.checkpoint_every, "--checkpoint-every", 0);
    topts.eval_every = run.eval_every.empty() ? std::max(buffer, rounded / 10) : parseCount(run.eval_every, "--eval-every", 0);
    topts.eval_episodes = int(parseCount(run.eval_episodes, "--eval-episodes", 0));
    topts.info_columns = {"completion_time_s", "episode_reward"};
    topts.eval_max_steps = long(settings.env.max_steps) + 1;  // the env truncates at max_steps
    const dist::TrainingGroup group(comm);
    topts.group = &group;
    const long long stopAfterSteps = stopAfter.empty() ? 0 : parseCount(stopAfter, "--stop-after", 1);
    if (envOpts.traffic == experiment::TrafficMode::Continuing && topts.eval_episodes > 0)
      return fail("--traffic: 'continuing' traffic cannot replay the training episode after an evaluation; "
                  "add --eval-episodes 0 or use --traffic recorded");
    {
      char* end = nullptr;
      topts.checkpoint_every_s = std::strtod(checkpointSeconds.c_str(), &end);
      if (checkpointSeconds.empty() || *end != '\0' || !(topts.checkpoint_every_s >= 0) ||
          !std::isfinite(topts.checkpoint_every_s))
        return fail("--checkpoint-every-s: '" + checkpointSeconds + "' must be a number of seconds >= 0");
    }
    topts.interrupt = &g_stop;
    // A run killed before its first checkpoint left its settings and nothing to continue from.
    const bool restart = topts.resume && !fs::exists(dir / "checkpoint.shmnn");
    if (restart) topts.resume = false;

    // Flags checked: build the env (this reads the net and starts SUMO, which may still reject
    // them), and only then write into the output directory.
    detect::setImageThreads(1);  // one core: the machine is shared, and the speed figures assume it
    running = true;
    const auto t0 = std::chrono::steady_clock::now();
    experiment::EnvBundle bundle = experiment::makeEnv(settings, net, envOpts);
    env::InspectionEnv& env = *bundle.env;
    if (root) {
      std::error_code ec;
      fs::create_directories(dir, ec);
      if (ec) throw core::Error("--out", "cannot create '" + dir.string() + "': " + ec.message());
      if (!topts.resume) writeArgsFile(dir / kArgsFile, tokens);
    }
    if (restart && root)  // said even with --quiet: the user asked to continue and gets a fresh start
      std::fprintf(stderr, "shm_train: no checkpoint in '%s' yet: starting the run again from its stored settings\n",
                   dir.string().c_str());
    if (!quiet) {
      const deck::Grid& g = env.deck().grid;
      std::fprintf(stderr, "shm_train: %s, grid %dx%d of %.0f m, %d surveyable cells, observation %d, detector %s, "
                           "density %s, traffic %s",
                   net.c_str(), g.cols, g.rows, g.cell_m, env.deck().surveyableCount(), env.observationSize(),
                   config::toString(settings.detect.kind), config::toString(settings.traffic.density),
                   experiment::toString(envOpts.traffic));
      if (bundle.recording)
        std::fprintf(stderr, " (%.0f s recorded, %.1f vehicles on the deck on average, in %.1f s)",
                     double(bundle.recording->frames()) * bundle.recording->stepLength(),
                     bundle.recording->meanVehicles(),
                     std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
      std::fprintf(stderr, "\nshm_train: %lld steps in rollouts of %lld -> %s%s\n", rounded, buffer, dir.string().c_str(),
                   topts.resume ? " (resuming)" : "");
      if (comm.size() > 1) std::fprintf(stderr, "shm_train: data-parallel over %d ranks\n", comm.size());
    }

    std::signal(SIGINT, onSignal);
    std::signal(SIGTERM, onSignal);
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
    const rl::TrainResult res = rl::train(env, settings.ppo, topts, callback);
    if (progress) progress->finish();
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (res.stopped) {
      std::fprintf(stderr, "shm_train: stopped at step %lld after %s; continue with: shm_train --resume %s\n",
                   (long long)res.steps, core::formatDuration(wall).c_str(), dir.string().c_str());
      return planned ? 0 : 128 + g_signal.load();
    }
    if (!quiet)
      std::fprintf(stderr, "shm_train: %lld steps, %lld updates in %s; final eval mean reward %s; wrote %s\n",
                   (long long)res.steps, (long long)res.updates, core::formatDuration(wall).c_str(),
                   res.last_eval.episodes.empty() ? "-" : fmt(res.last_eval.mean_reward).c_str(),
                   res.policy_path.c_str());
    return 0;
  } catch (const core::Error& e) {
    const int code = fail(e.what());
    if (running && comm.size() > 1) comm.abort(code);
    return code;
  } catch (const std::bad_alloc&) {
    const int code = fail("out of memory (std::bad_alloc) while setting up or training");
    if (running && comm.size() > 1) comm.abort(code);
    return code;
  } catch (const std::exception& e) {  // a library's own exception (filesystem, say): one line too
    const int code = fail(e.what());
    if (running && comm.size() > 1) comm.abort(code);
    return code;
  }
}
