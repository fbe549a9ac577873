#include "rl/collector.hpp"

#include "core/error.hpp"
#include "core/bytes.hpp"
#include "rl/seeds.hpp"

#include <limits>

namespace shm::rl {

void Collector::restore(Env& env) {
  obs_ = env.reset(deriveSeed(seed_, Stream::Episode, episode_));
  for (std::size_t i = 0; i < actions_.size(); ++i) {
    StepResult r = env.step(actions_[i]);
    if (r.terminated || r.truncated)
      throw core::Error("rl", "replaying episode " + std::to_string(episode_) + " ended at step " + std::to_string(i + 1) +
                                  " of " + std::to_string(actions_.size()) + ": the environment is not deterministic");
    obs_ = std::move(r.observation);
  }
  live_ = true;
}

void Collector::collect(Env& env, const ActorCritic<float>& model, RolloutBuffer& buf, const PpoConfig& cfg,
                        core::Rng& rng, Policy* teacher, bool teacher_acts) {
  if (!live_) throw core::Error("rl", "collector: restore() the environment before collecting");
  if (teacher_acts && !teacher) throw core::Error("rl", "collector: the teacher is to act, but none is given");
  buf.clear();
  while (!buf.full()) {
    const ActionMask mask = env.actionMask();
    const int taught = teacher ? teacher->act(obs_, mask, rng) : -1;
    ActStep s;
    if (teacher_acts) {  // cloning reads no log-probability of the taken action
      s.action = taught;
      s.value = model.value(obs_);
    } else {
      s = model.act(obs_, mask, rng, false);
    }
    StepResult r = env.step(s.action);
    actions_.push_back(s.action);
    reward_ += r.reward;
    ++steps_;
    const bool end = r.terminated || r.truncated;
    const float end_value = r.truncated && !r.terminated ? model.value(r.observation) : 0.0f;
    buf.add(obs_, mask, s.action, s.log_prob, s.value, float(r.reward), end, end_value, taught);
    if (end) {
      recent_.push_back({reward_, int(actions_.size()), std::move(r.info)});
      if (recent_.size() > kWindow) recent_.pop_front();
      ++episode_;
      actions_.clear();
      reward_ = 0;
      obs_ = env.reset(deriveSeed(seed_, Stream::Episode, episode_));
    } else {
      obs_ = std::move(r.observation);
    }
  }
  buf.finish(model.value(obs_), cfg.gamma, cfg.gae_lambda);
}

double Collector::meanReward() const {
  if (recent_.empty()) return std::numeric_limits<double>::quiet_NaN();
  double s = 0;
  for (const EpisodeRecord& e : recent_) s += e.reward;
  return s / double(recent_.size());
}

double Collector::meanLength() const {
  if (recent_.empty()) return std::numeric_limits<double>::quiet_NaN();
  double s = 0;
  for (const EpisodeRecord& e : recent_) s += e.length;
  return s / double(recent_.size());
}

double Collector::meanInfo(const std::string& key) const {
  double s = 0;
  int n = 0;
  for (const EpisodeRecord& e : recent_)
    if (auto it = e.info.find(key); it != e.info.end()) {
      s += it->second;
      ++n;
    }
  return n > 0 ? s / n : std::numeric_limits<double>::quiet_NaN();
}

std::string Collector::saveState() const {
  core::ByteWriter w;
  w.put<std::uint64_t>(seed_);
  w.put<std::uint64_t>(episode_);
  w.put<std::int64_t>(steps_);
  w.put<double>(reward_);
  w.put<std::uint64_t>(actions_.size());
  for (int a : actions_) w.put<std::int32_t>(a);
  w.put<std::uint64_t>(recent_.size());
  for (const EpisodeRecord& e : recent_) {
    w.put<double>(e.reward);
    w.put<std::int32_t>(e.length);
    w.put<std::uint64_t>(e.info.size());
    for (const auto& [k, v] : e.info) {
      w.putString(k);
      w.put<double>(v);
    }
  }
  return w.bytes();
}

void Collector::loadState(const std::string& bytes) {
  core::ByteReader r(bytes, "rl", "checkpoint state is truncated");
  Collector c(r.get<std::uint64_t>());
  c.episode_ = r.get<std::uint64_t>();
  c.steps_ = r.get<std::int64_t>();
  c.reward_ = r.get<double>();
  const auto na = r.get<std::uint64_t>();
  if (na > bytes.size()) throw core::Error("rl", "checkpoint state is truncated");
  for (std::uint64_t i = 0; i < na; ++i) c.actions_.push_back(r.get<std::int32_t>());
  const auto ne = r.get<std::uint64_t>();
  if (ne > kWindow) throw core::Error("rl", "checkpoint state holds " + std::to_string(ne) + " recent episodes");
  for (std::uint64_t i = 0; i < ne; ++i) {
    EpisodeRecord e;
    e.reward = r.get<double>();
    e.length = r.get<std::int32_t>();
    const auto ni = r.get<std::uint64_t>();
    for (std::uint64_t k = 0; k < ni; ++k) {
      std::string key = r.getString();
      e.info[key] = r.get<double>();
    }
    c.recent_.push_back(std::move(e));
  }
  if (!r.atEnd()) throw core::Error("rl", "checkpoint state has trailing bytes");
  *this = std::move(c);
}

}  // namespace shm::rl
