#include "rl/trainer.hpp"

#include "core/error.hpp"
#include "nn/param_file.hpp"
#include "rl/bytes.hpp"
#include "rl/collector.hpp"
#include "rl/seeds.hpp"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace shm::rl {
namespace {

namespace fs = std::filesystem;
constexpr const char* kStateTag = "shm-ppo-trainer/1";

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.9g", v);
  return b;
}

// A CSV file that is rewritten from its header on a fresh run and, on resume, cut back to the rows of
// updates the checkpoint holds (later rows belong to work the checkpoint does not remember).
class Csv {
public:
  Csv(const fs::path& path, const std::string& header, bool resume, std::int64_t keep_upto) : path_(path) {
    std::string body = header + "\n";
    if (resume && fs::exists(path)) {
      std::ifstream in(path);
      std::string line;
      std::getline(in, line);
      while (std::getline(in, line)) {
        // Rows whose update number does not parse are half-written lines from an interrupted run.
        char* end = nullptr;
        const long long update = std::strtoll(line.c_str(), &end, 10);
        if (end != line.c_str() && *end == ',' && update <= keep_upto) body += line + "\n";
      }
    }
    std::ofstream out(path, std::ios::trunc);
    out << body;
    if (!out) throw core::Error("train", "cannot write '" + path.string() + "'");
  }
  void row(const std::string& line) {
    std::ofstream out(path_, std::ios::app);
    out << line << "\n";
    if (!out) throw core::Error("train", "cannot write '" + path_.string() + "'");
  }

private:
  fs::path path_;
};

std::string encodeState(std::uint64_t seed, std::int64_t updates, const Collector& col) {
  ByteWriter w;
  w.putString(kStateTag);
  w.put<std::uint64_t>(seed);
  w.put<std::int64_t>(updates);
  w.putString(col.saveState());
  return w.bytes();
}

void saveCheckpoint(const std::string& path, const Ppo& ppo, std::uint64_t seed, std::int64_t updates,
                    const Collector& col) {
  nn::saveModel<float>(path, {&ppo.model().actor(), &ppo.model().critic()}, &ppo.optimizer().state(),
                       encodeState(seed, updates, col));
}

// Loads the checkpoint into ppo and col; returns the number of updates it holds.
std::int64_t loadCheckpoint(const std::string& path, Ppo& ppo, std::uint64_t seed, Collector& col) {
  if (!fs::exists(path)) throw core::Error("train", "cannot resume: no checkpoint '" + path + "'");
  nn::AdamState<float> adam;
  std::string extra;
  ActorCritic<float> model = ppo.model();
  nn::loadModel<float>(path, {&model.actor(), &model.critic()}, &adam, &extra);
  std::int64_t updates = 0;
  Collector c(seed);
  try {
    ByteReader r(extra);
    if (r.getString() != kStateTag) throw core::Error("rl", "not a PPO trainer checkpoint");
    const auto saved_seed = r.get<std::uint64_t>();
    if (saved_seed != seed)
      throw core::Error("rl", "written with seed " + std::to_string(saved_seed) + ", this run has seed " +
                                  std::to_string(seed));
    updates = r.get<std::int64_t>();
    c.loadState(r.getString());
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

}  // namespace

void savePolicy(const std::string& path, const ActorCritic<float>& model) {
  nn::saveModel<float>(path, {&model.actor(), &model.critic()});
}

ActorCritic<float> loadPolicy(const std::string& path, int obs_size, int num_actions, const std::vector<int>& hidden) {
  core::Rng unused(0);  // the weights are overwritten by the file
  ActorCritic<float> model(obs_size, num_actions, hidden, unused);
  nn::loadModel<float>(path, {&model.actor(), &model.critic()});
  return model;
}

TrainResult train(Env& env, const config::PpoConfig& cfg, const TrainOptions& opts, const TrainCallback& callback) {
  if (opts.steps <= 0) throw core::Error("train", "steps must be >= 1 (got " + std::to_string(opts.steps) + ")");
  if (opts.out_dir.empty()) throw core::Error("train", "no output directory given");
  if (opts.eval_episodes < 0) throw core::Error("train", "eval episodes must be >= 0");
  std::error_code ec;
  fs::create_directories(opts.out_dir, ec);
  if (ec) throw core::Error("train", "cannot create '" + opts.out_dir + "': " + ec.message());
  const fs::path dir(opts.out_dir);

  TrainResult res;
  res.checkpoint_path = (dir / "checkpoint.shmnn").string();
  res.policy_path = (dir / "policy.shmnn").string();
  res.curve_path = (dir / "learning_curve.csv").string();

  Ppo ppo(env.observationSize(), env.numActions(), cfg, opts.seed);
  Collector collector(opts.seed);
  std::int64_t updates = opts.resume ? loadCheckpoint(res.checkpoint_path, ppo, opts.seed, collector) : 0;
  const std::int64_t total = (opts.steps + cfg.buffer - 1) / cfg.buffer;

  std::string header = "update,steps,mean_reward,mean_length";
  for (const std::string& k : opts.info_columns) header += ",mean_" + k;
  header += ",policy_loss,value_loss,entropy_loss,approx_kl,clip_frac,explained_var,learning_rate,epochs,sps";
  Csv curve(res.curve_path, header, opts.resume, updates);
  Csv evals(dir / "eval.csv", "update,steps,episodes,mean_reward,mean_length", opts.resume, updates);

  RolloutBuffer buf(cfg.buffer, env.observationSize(), env.numActions());
  collector.restore(env);
  while (updates < total) {
    const auto t0 = std::chrono::steady_clock::now();
    const std::int64_t steps_before = collector.steps();
    core::Rng rng(deriveSeed(opts.seed, Stream::Rollout, std::uint64_t(updates)));
    collector.collect(env, ppo.model(), buf, cfg, rng);
    UpdateLog log;
    log.stats = ppo.update(buf, updates, ppo.learningRate(updates, total));
    log.update = ++updates;
    log.total_updates = total;
    log.steps = collector.steps();
    log.steps_per_second = double(buf.size()) / std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    log.mean_reward = collector.meanReward();
    log.mean_length = collector.meanLength();
    for (const std::string& k : opts.info_columns) log.info[k] = collector.meanInfo(k);

    const bool last = updates == total;
    if (opts.eval_episodes > 0 && (last || crossed(steps_before, log.steps, opts.eval_every))) {
      PpoPolicy greedy(ppo.model(), true);
      log.eval = runEpisodes(env, greedy, opts.eval_episodes, opts.seed, opts.eval_max_steps);
      log.evaluated = true;
      collector.restore(env);  // evaluation moved the env away from the training episode
      std::ostringstream e;
      e << log.update << ',' << log.steps << ',' << opts.eval_episodes << ',' << num(log.eval.mean_reward) << ','
        << num(log.eval.mean_length);
      evals.row(e.str());
      res.last_eval = log.eval;
    }
    std::ostringstream row;
    row << log.update << ',' << log.steps << ',' << num(log.mean_reward) << ',' << num(log.mean_length);
    for (const std::string& k : opts.info_columns) row << ',' << num(log.info[k]);
    const UpdateStats& s = log.stats;
    for (double v : {s.policy_loss, s.value_loss, s.entropy_loss, s.approx_kl, s.clip_fraction, s.explained_variance,
                     s.learning_rate})
      row << ',' << num(v);
    row << ',' << s.epochs << ',' << num(log.steps_per_second);
    curve.row(row.str());

    const bool go_on = callback ? callback(log) : true;
    if (last || !go_on || crossed(steps_before, log.steps, opts.checkpoint_every))
      saveCheckpoint(res.checkpoint_path, ppo, opts.seed, updates, collector);
    if (!go_on && !last) {
      res.stopped = true;
      res.last_eval = {};
      break;
    }
  }
  res.updates = updates;
  res.steps = collector.steps();
  savePolicy(res.policy_path, ppo.model());
  return res;
}

}  // namespace shm::rl
