#include "rl/trainer.hpp"

#include "core/error.hpp"
#include "nn/param_file.hpp"
#include "core/bytes.hpp"
#include "rl/collector.hpp"
#include "rl/data_parallel.hpp"
#include "rl/policy_file.hpp"
#include "rl/seeds.hpp"

#include <chrono>
#include <filesystem>
#include <optional>

namespace shm::rl {
namespace {

namespace fs = std::filesystem;
constexpr const char* kStateTag = "shm-ppo-trainer/1";
constexpr const char* kGroupStateTag = "shm-ppo-trainer-ranks/1";

// One rank's state uses the original layout; a data-parallel run stores every rank's collector.
std::string encodeState(std::uint64_t seed, std::int64_t updates, const std::vector<std::string>& collectors) {
  core::ByteWriter w;
  w.putString(collectors.size() == 1 ? kStateTag : kGroupStateTag);
  w.put<std::uint64_t>(seed);
  w.put<std::int64_t>(updates);
  if (collectors.size() > 1) w.put<std::uint32_t>(std::uint32_t(collectors.size()));
  for (const std::string& c : collectors) w.putString(c);
  return w.bytes();
}

void saveCheckpoint(const std::string& path, const Ppo& ppo, std::uint64_t seed, std::int64_t updates,
                    const std::vector<std::string>& collectors) {
  nn::saveModel<float>(path, {&ppo.model().actor(), &ppo.model().critic()}, &ppo.optimizer().state(),
                       encodeState(seed, updates, collectors));
}

// Loads the checkpoint into ppo and col (rank `rank` of `ranks`); returns the number of updates it holds.
std::int64_t loadCheckpoint(const std::string& path, Ppo& ppo, std::uint64_t seed, Collector& col, int rank,
                            int ranks) {
  if (!fs::exists(path)) throw core::Error("train", "cannot resume: no checkpoint '" + path + "'");
  nn::AdamState<float> adam;
  std::string extra;
  ActorCritic<float> model = ppo.model();
  nn::loadModel<float>(path, {&model.actor(), &model.critic()}, &adam, &extra);
  std::int64_t updates = 0;
  Collector c(rankSeed(seed, rank));
  try {
    core::ByteReader r(extra, "rl", "checkpoint state is truncated");
    const std::string tag = r.getString();
    if (tag != kStateTag && tag != kGroupStateTag) throw core::Error("rl", "not a PPO trainer checkpoint");
    const auto saved_seed = r.get<std::uint64_t>();
    if (saved_seed != seed)
      throw core::Error("rl", "written with seed " + std::to_string(saved_seed) + ", this run has seed " +
                                  std::to_string(seed));
    updates = r.get<std::int64_t>();
    const std::uint32_t saved_ranks = tag == kStateTag ? 1 : r.get<std::uint32_t>();
    if (saved_ranks != std::uint32_t(ranks))
      throw core::Error("rl", "written by " + std::to_string(saved_ranks) + " rank(s), this run has " +
                                  std::to_string(ranks));
    for (int i = 0; i < ranks; ++i) {
      std::string state = r.getString();
      if (i == rank) c.loadState(state);
    }
    if (!r.atEnd()) throw core::Error("rl", "trailing bytes after the trainer state");
  } catch (const core::Error& e) {
    throw core::Error("model", "'" + path + "': " + e.what());
  }
  ppo.model() = std::move(model);
  ppo.optimizer().setState(std::move(adam));
  col = std::move(c);
  return updates;
}

bool crossed(std::int64_t before, std::int64_t after, std::int64_t every) {
  return every > 0 && before / every != after / every;
}

double steadySeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace

TrainResult train(Env& env, const PpoConfig& cfg, const TrainOptions& opts, const TrainCallback& callback) {
  if (opts.steps <= 0) throw core::Error("train", "steps must be >= 1 (got " + std::to_string(opts.steps) + ")");
  if (opts.out_dir.empty()) throw core::Error("train", "no output directory given");
  if (opts.eval_episodes < 0) throw core::Error("train", "eval episodes must be >= 0");
  if (!cfg.teacher.empty() && !opts.teacher)
    throw core::Error("train", "ppo.teacher = '" + cfg.teacher + "', but no teacher policy was built for it");
  const DataParallel ranks(opts.group);
  const bool root = ranks.root();
  const fs::path dir(opts.out_dir);
  if (root) {
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) throw core::Error("train", "cannot create '" + opts.out_dir + "': " + ec.message());
  }

  TrainResult res;
  res.checkpoint_path = (dir / "checkpoint.shmnn").string();
  res.policy_path = (dir / "policy.shmnn").string();
  res.curve_path = TrainingLog::curvePath(dir).string();

  Ppo ppo(env.observationSize(), env.numActions(), cfg, opts.seed);
  const std::uint64_t seed = rankSeed(opts.seed, ranks.rank());
  Collector collector(seed);
  std::int64_t updates =
      opts.resume ? loadCheckpoint(res.checkpoint_path, ppo, opts.seed, collector, ranks.rank(), ranks.size()) : 0;
  const std::int64_t batch = std::int64_t(cfg.buffer) * ranks.size();  // steps of one update over all ranks
  const std::int64_t total = (opts.steps + batch - 1) / batch;
  ranks.join(ppo);
  std::optional<TrainingLog> log_files;
  if (root) log_files.emplace(dir, opts.info_columns, opts.resume, updates);

  const auto interrupted = [&opts] { return opts.interrupt && opts.interrupt->load(); };
  const std::function<double()> clock = opts.clock ? opts.clock : steadySeconds;
  double last_checkpoint_s = clock();
  double iteration_start_s = last_checkpoint_s;
  const auto checkpoint = [&](const Collector& state) {
    const std::vector<std::string> states = ranks.gatherStates(state);
    if (root) saveCheckpoint(res.checkpoint_path, ppo, opts.seed, updates, states);
    last_checkpoint_s = clock();
  };

  if (!opts.resume && cfg.bc_steps > 0) {
    const int per_rank = (cfg.bc_steps + ranks.size() - 1) / ranks.size();
    RolloutBuffer demos(per_rank, env.observationSize(), env.numActions());
    Collector teacher(deriveSeed(seed, Stream::Teacher, 0));
    teacher.restore(env);
    core::Rng rng(deriveSeed(seed, Stream::Teacher, 1));
    PpoConfig returns = cfg;
    returns.gae_lambda = 1.0;  // the critic learns the teacher's discounted returns, not its own guesses
    teacher.collect(env, ppo.model(), demos, returns, rng, opts.teacher, true);
    res.clone = ppo.clone(demos);
    res.cloned = true;
  }

  RolloutBuffer buf(cfg.buffer, env.observationSize(), env.numActions());
  collector.restore(env);
  while (updates < total) {
    const auto t0 = std::chrono::steady_clock::now();
    const std::int64_t steps_before = collector.steps() * ranks.size();
    const Collector before = collector;  // what a checkpoint holds if an interrupt ends this rollout
    core::Rng rng(deriveSeed(seed, Stream::Rollout, std::uint64_t(updates)));
    const double kickstart = ppo.kickstartCoef(steps_before);
    collector.collect(env, ppo.model(), buf, cfg, rng, kickstart > 0 ? opts.teacher : nullptr);
    if (ranks.rootFlags<1>({root && interrupted()})[0]) {
      collector = before;
      if (updates > 0) checkpoint(collector);  // before the first update there is nothing to keep
      res.stopped = true;
      break;
    }
    UpdateLog log;
    log.stats = ppo.update(buf, updates, ppo.learningRate(updates, total), kickstart);
    log.update = ++updates;
    log.total_updates = total;
    log.steps = collector.steps() * ranks.size();
    ranks.summarise(collector, opts.info_columns, log);
    if (updates % kSyncCheckEvery == 0 || updates == total) ranks.checkInSync(ppo.model(), updates);
    log.steps_per_second = double(buf.size()) * ranks.size() /
                           std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

    const bool last = updates == total;
    if (root && opts.eval_episodes > 0 && (last || crossed(steps_before, log.steps, opts.eval_every))) {
      PpoPolicy greedy(ppo.model(), true);
      log.eval = runEpisodes(env, greedy, opts.eval_episodes, opts.seed, opts.eval_max_steps);
      log.evaluated = true;
      collector.restore(env);  // evaluation moved the env away from the training episode
      log_files->evaluation(log, opts.eval_episodes);
      res.last_eval = log.eval;
    }
    if (root) log_files->update(log);

    bool go_on = true, due = false;
    if (root) {
      go_on = (!callback || callback(log)) && !interrupted();
      // Due when the next update, taking as long as this one, would end past the interval: a kill
      // then loses at most checkpoint_every_s, not that plus one (possibly long) update.
      const double now_s = clock();
      const double iteration_s = now_s - iteration_start_s;
      iteration_start_s = now_s;
      due = opts.checkpoint_every_s > 0 && now_s - last_checkpoint_s + iteration_s >= opts.checkpoint_every_s;
    }
    const std::array<bool, 2> decided = ranks.rootFlags<2>({go_on, due});
    go_on = decided[0];
    due = decided[1];
    if (last || !go_on || due || crossed(steps_before, log.steps, opts.checkpoint_every)) checkpoint(collector);
    if (!go_on && !last) {
      res.stopped = true;
      res.last_eval = {};
      break;
    }
  }
  res.updates = updates;
  res.steps = collector.steps() * ranks.size();
  res.final_params = ppo.model().flatParams();
  if (root) savePolicy(res.policy_path, ppo.model());
  return res;
}

}  // namespace shm::rl
