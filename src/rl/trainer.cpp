#include "rl/trainer.hpp"

#include "core/error.hpp"
#include "nn/param_file.hpp"
#include "rl/bytes.hpp"
#include "rl/collector.hpp"
#include "rl/seeds.hpp"

#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <span>
#include <sstream>

namespace shm::rl {
namespace {

namespace fs = std::filesystem;
constexpr const char* kStateTag = "shm-ppo-trainer/1";
constexpr const char* kGroupStateTag = "shm-ppo-trainer-ranks/1";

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

// One rank's state uses the original layout; a data-parallel run stores every rank's collector.
std::string encodeState(std::uint64_t seed, std::int64_t updates, const std::vector<std::string>& collectors) {
  ByteWriter w;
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
    ByteReader r(extra);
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

std::span<float> span(nn::Vec<float>& v) { return {v.data(), std::size_t(v.size())}; }

// Every rank starts from rank 0's parameters.
void adoptRootParams(const Collective& group, ActorCritic<float>& model) {
  nn::Vec<float> p = model.flatParams();
  group.broadcast(span(p));
  model.setFlatParams(p);
}

// Identical gradients and Adam steps keep the ranks equal bit for bit; anything else is a bug (or a
// rank that computed differently), which must stop the run rather than train N different models.
void checkInSync(const Collective& group, const ActorCritic<float>& model, std::int64_t updates) {
  const nn::Vec<float> mine = model.flatParams();
  nn::Vec<float> root = mine;
  group.broadcast(span(root));
  std::array<double, 1> differ{std::memcmp(mine.data(), root.data(), sizeof(float) * std::size_t(mine.size())) ? 1.0 : 0.0};
  group.allreduceSum(differ);
  if (differ[0] > 0)
    throw core::Error("train", "ranks diverged: " + std::to_string(int(differ[0])) + " of " +
                                   std::to_string(group.size()) + " ranks hold other parameters than rank 0 after update " +
                                   std::to_string(updates));
}

// The recent-episode means over every rank's episodes: sums and counts are reduced, then divided.
void groupMeans(const Collective& group, const Collector& col, const std::vector<std::string>& keys, UpdateLog& log) {
  std::vector<double> s(3 + 2 * keys.size(), 0.0);
  for (const EpisodeRecord& e : col.recent()) {
    s[0] += 1;
    s[1] += e.reward;
    s[2] += e.length;
    for (std::size_t k = 0; k < keys.size(); ++k)
      if (const auto it = e.info.find(keys[k]); it != e.info.end()) {
        s[3 + 2 * k] += it->second;
        s[4 + 2 * k] += 1;
      }
  }
  group.allreduceSum(s);
  const auto mean = [](double sum, double n) { return n > 0 ? sum / n : std::nan(""); };
  log.mean_reward = mean(s[1], s[0]);
  log.mean_length = mean(s[2], s[0]);
  for (std::size_t k = 0; k < keys.size(); ++k) log.info[keys[k]] = mean(s[3 + 2 * k], s[4 + 2 * k]);
}

// The update's losses and diagnostics averaged over the ranks (grad_norm is already common to all).
void groupStats(const Collective& group, UpdateStats& st) {
  std::array<double, 6> v{st.policy_loss, st.value_loss, st.entropy_loss, st.approx_kl, st.clip_fraction,
                          st.explained_variance};
  group.allreduceSum(v);
  for (double& x : v) x /= group.size();
  st.policy_loss = v[0];
  st.value_loss = v[1];
  st.entropy_loss = v[2];
  st.approx_kl = v[3];
  st.clip_fraction = v[4];
  st.explained_variance = v[5];
}

bool crossed(std::int64_t before, std::int64_t after, std::int64_t every) {
  return every > 0 && before / every != after / every;
}

// Rank 0's flags, the same on every rank (each rank's own signal handler and clock may disagree).
template <std::size_t N>
std::array<bool, N> rootFlags(const Collective* group, std::array<bool, N> flags) {
  if (!group) return flags;
  std::array<float, N> f{};
  for (std::size_t i = 0; i < N; ++i) f[i] = flags[i] ? 1.0f : 0.0f;
  group->broadcast(f);
  for (std::size_t i = 0; i < N; ++i) flags[i] = f[i] != 0.0f;
  return flags;
}

double steadySeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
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
  const Collective* group = opts.group && opts.group->size() > 1 ? opts.group : nullptr;
  const int rank = group ? group->rank() : 0, ranks = group ? group->size() : 1;
  const bool root = rank == 0;
  const fs::path dir(opts.out_dir);
  if (root) {
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) throw core::Error("train", "cannot create '" + opts.out_dir + "': " + ec.message());
  }

  TrainResult res;
  res.checkpoint_path = (dir / "checkpoint.shmnn").string();
  res.policy_path = (dir / "policy.shmnn").string();
  res.curve_path = (dir / "learning_curve.csv").string();

  Ppo ppo(env.observationSize(), env.numActions(), cfg, opts.seed);
  const std::uint64_t seed = rankSeed(opts.seed, rank);
  Collector collector(seed);
  std::int64_t updates =
      opts.resume ? loadCheckpoint(res.checkpoint_path, ppo, opts.seed, collector, rank, ranks) : 0;
  const std::int64_t batch = std::int64_t(cfg.buffer) * ranks;  // steps of one update over all ranks
  const std::int64_t total = (opts.steps + batch - 1) / batch;
  if (group) {
    adoptRootParams(*group, ppo.model());
    ppo.setCollective(group);
    ppo.setGradientHook([group](Eigen::VectorXf& g) {
      group->allreduceSum(std::span<float>(g.data(), std::size_t(g.size())));
      g /= float(group->size());
    });
  }

  std::string header = "update,steps,mean_reward,mean_length";
  for (const std::string& k : opts.info_columns) header += ",mean_" + k;
  header += ",policy_loss,value_loss,entropy_loss,approx_kl,clip_frac,explained_var,learning_rate,epochs,sps";
  std::optional<Csv> curve, evals;
  if (root) {
    curve.emplace(res.curve_path, header, opts.resume, updates);
    evals.emplace(dir / "eval.csv", "update,steps,episodes,mean_reward,mean_length", opts.resume, updates);
  }

  const auto interrupted = [&opts] { return opts.interrupt && opts.interrupt->load(); };
  const std::function<double()> clock = opts.clock ? opts.clock : steadySeconds;
  double last_checkpoint_s = clock();
  const auto checkpoint = [&](const Collector& state) {
    const std::vector<std::string> states = group ? group->gather(state.saveState())
                                                  : std::vector<std::string>{state.saveState()};
    if (root) saveCheckpoint(res.checkpoint_path, ppo, opts.seed, updates, states);
    last_checkpoint_s = clock();
  };

  RolloutBuffer buf(cfg.buffer, env.observationSize(), env.numActions());
  collector.restore(env);
  while (updates < total) {
    const auto t0 = std::chrono::steady_clock::now();
    const std::int64_t steps_before = collector.steps() * ranks;
    const Collector before = collector;  // what a checkpoint holds if an interrupt ends this rollout
    core::Rng rng(deriveSeed(seed, Stream::Rollout, std::uint64_t(updates)));
    collector.collect(env, ppo.model(), buf, cfg, rng);
    if (rootFlags<1>(group, {root && interrupted()})[0]) {
      collector = before;
      if (updates > 0) checkpoint(collector);  // before the first update there is nothing to keep
      res.stopped = true;
      break;
    }
    UpdateLog log;
    log.stats = ppo.update(buf, updates, ppo.learningRate(updates, total));
    log.update = ++updates;
    log.total_updates = total;
    log.steps = collector.steps() * ranks;
    if (group) {
      groupStats(*group, log.stats);
      groupMeans(*group, collector, opts.info_columns, log);
      if (updates % kSyncCheckEvery == 0 || updates == total) checkInSync(*group, ppo.model(), updates);
    } else {
      log.mean_reward = collector.meanReward();
      log.mean_length = collector.meanLength();
      for (const std::string& k : opts.info_columns) log.info[k] = collector.meanInfo(k);
    }
    log.steps_per_second = double(buf.size()) * ranks /
                           std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

    const bool last = updates == total;
    if (root && opts.eval_episodes > 0 && (last || crossed(steps_before, log.steps, opts.eval_every))) {
      PpoPolicy greedy(ppo.model(), true);
      log.eval = runEpisodes(env, greedy, opts.eval_episodes, opts.seed, opts.eval_max_steps);
      log.evaluated = true;
      collector.restore(env);  // evaluation moved the env away from the training episode
      std::ostringstream e;
      e << log.update << ',' << log.steps << ',' << opts.eval_episodes << ',' << num(log.eval.mean_reward) << ','
        << num(log.eval.mean_length);
      evals->row(e.str());
      res.last_eval = log.eval;
    }
    if (root) {
      std::ostringstream row;
      row << log.update << ',' << log.steps << ',' << num(log.mean_reward) << ',' << num(log.mean_length);
      for (const std::string& k : opts.info_columns) row << ',' << num(log.info[k]);
      const UpdateStats& s = log.stats;
      for (double v : {s.policy_loss, s.value_loss, s.entropy_loss, s.approx_kl, s.clip_fraction,
                       s.explained_variance, s.learning_rate})
        row << ',' << num(v);
      row << ',' << s.epochs << ',' << num(log.steps_per_second);
      curve->row(row.str());
    }

    bool go_on = true, due = false;
    if (root) {
      go_on = (!callback || callback(log)) && !interrupted();
      due = opts.checkpoint_every_s > 0 && clock() - last_checkpoint_s >= opts.checkpoint_every_s;
    }
    const std::array<bool, 2> decided = rootFlags<2>(group, {go_on, due});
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
  res.steps = collector.steps() * ranks;
  res.final_params = ppo.model().flatParams();
  if (root) savePolicy(res.policy_path, ppo.model());
  return res;
}

}  // namespace shm::rl
